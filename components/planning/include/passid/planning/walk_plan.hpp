// Walking pattern generator: footsteps from a goal, the CoM by ZMP preview, swing trajectories.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "passid/dynamics/spatial.hpp"
#include "passid/planning/zmp_preview.hpp"
#include "passid/scenario/walk_settings.hpp"

namespace passid::planning {

// The walk's settings are the scenario's planner.walk section (scenario/walk_settings.hpp).
using scenario::TankDesignSettings;
using scenario::WalkSettings;

/// One step: `side` 0 = left, 1 = right; the foot leaves `from` at t_lift and lands at `to`
/// (sole frame placements, world) at t_land.
struct Footstep {
  int side = 0;
  double t_lift = 0.0, t_land = 0.0;
  dynamics::SE3 from, to;
};

/// A whole walk: the contact sequence and the CoM trajectory (samples every `dt`, from t = 0),
/// the model's ZMP and its reference (for plots and checks).
struct WalkPlan {
  std::vector<Footstep> steps;
  dynamics::SE3 left0, right0;  ///< initial sole placements
  double dt = 0.005;
  std::vector<Eigen::Vector3d> com, com_vel, com_acc;
  std::vector<Eigen::Vector2d> zmp, zmp_ref;
  double t_end = 0.0;  ///< the CoM is at rest from here on
};

/// The surface under a sole centred at xy with heading yaw: its height and unit normal; false
/// when there is none (outside the map). The default is flat ground at height 0.
using SupportQuery =
    std::function<bool(const Eigen::Vector2d& xy, double yaw, double& height, Eigen::Vector3d& n)>;

/// Flat ground at height 0 (normal +z).
SupportQuery flatGround();

/// The footsteps of `settings` from the initial soles (straight ahead along the initial
/// heading): first_step, then step_length, the feet together at `distance`; each foothold's
/// height and normal from `support`. Throws std::invalid_argument naming the field when the
/// numbers do not make a plan (e.g. the last step is not last_step).
std::vector<Footstep> planFootsteps(const WalkSettings& settings, const dynamics::SE3& left0,
                                    const dynamics::SE3& right0, const SupportQuery& support);

/// The ZMP reference of a contact sequence (piecewise linear: on the stance foot in single
/// support, across in double support) sampled every settings.preview.dt, the preview CoM from
/// com0 at rest, its height following the footholds; fills every field of the plan.
WalkPlan planWalk(const WalkSettings& settings, std::vector<Footstep> steps,
                  const dynamics::SE3& left0, const dynamics::SE3& right0,
                  const Eigen::Vector3d& com0);

/// "" or why the plan cannot be walked: times not increasing or non-finite, a step longer or
/// higher than the limits, feet closer than min_step_width, a CoM sample far from the feet.
std::string validateWalkPlan(const WalkSettings& settings, const WalkPlan& plan);

}  // namespace passid::planning
