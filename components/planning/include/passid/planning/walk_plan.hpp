// Walking pattern generator: footsteps from a goal, the CoM by ZMP preview, swing trajectories.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "passid/dynamics/spatial.hpp"
#include "passid/planning/zmp_preview.hpp"

namespace passid::planning {

/// planner.walk.tank_design: off, the controller's tank is used as configured (the paper's
/// 5 J / -1 W); on, E_max, E_init and P_low come from designWalkTank (tank_design.hpp).
struct TankDesignSettings {
  bool enabled = false;
  double energy_margin = 3.0;  ///< E_max = energy_margin * the largest energy one step draws
  double power_margin = 2.0;   ///< P_low = -power_margin * the largest power the references ask
};

/// The walk's parameters (planner.walk of a scenario; components/planning/README.md).
struct WalkSettings {
  double distance = 1.0;     ///< [m] forward travel of each foot (the goal)
  double step_length = 0.2;  ///< [m] advance of the swing foot on a regular step
  double first_step = 0.1;   ///< [m] advance of the first step
  double last_step = 0.1;    ///< [m] advance of the last step (must be what the plan leaves)
  bool right_first = true;
  double start_time = 0.5;        ///< [s] standing still before the CoM moves
  double first_shift = 1.5;       ///< [s] the quasi-static CoM shift onto the first stance foot
  double single_support = 1.2;    ///< [s]
  double double_support = 0.2;    ///< [s]
  double final_shift = 1.0;       ///< [s] the CoM back between the feet after the last step
  double release_duration = 0.2;  ///< [s] contact force ramp to 0 before each lift-off
  double step_height = 0.05;      ///< [m] swing apex above the higher of the two footholds
  double touchdown_depth = 0.0;   ///< [m] the swing ends this far below the foothold
  double com_segment = 0.1;       ///< [s] length of the CoM's quintic pieces
  Eigen::Vector2d zmp_offset = {-0.005, 0.0};       ///< [m] sole-frame point the ZMP aims at
  Eigen::Vector2d sole_half_size = {0.105, 0.069};  ///< [m] of the sole rectangle (terrain)
  double edge_clearance = 0.05;  ///< [m] a foothold keeps this far (along x) from a step edge
  double max_adjust = 0.15;      ///< [m] how far a foothold may move to find flat support
  PreviewSettings preview;       ///< com_height is set from the robot at planning
  // names in the controller
  std::string left_contact = "left_foot", right_contact = "right_foot";
  std::string left_task = "left_foot_motion", right_task = "right_foot_motion";
  std::string com_task = "com";
  // reachability (validation of every plan, external ones included)
  double max_step_length = 0.45;  ///< [m] swing foot target to the stance foot, horizontal
  double max_step_height = 0.15;  ///< [m] |height change| of one step
  double min_step_width = 0.10;   ///< [m] lateral distance between the feet
  double max_com_offset = 0.40;   ///< [m] CoM to the feet's midpoint, horizontal
  TankDesignSettings tank_design;
};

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
