// The energy tank of a walk designed from its reference trajectories (the paper's Sec. VI-B/VII).
#pragma once

#include <Eigen/Core>

#include "passid/dynamics/model.hpp"
#include "passid/planning/walk_plan.hpp"
#include "passid/planning/walk_timeline.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid::planning {

/// What the references ask of the tank, and the tank that pays it.
struct TankDesign {
  double swing_energy = 0.0;  ///< [J] the most lifting and moving one swing leg takes
  double com_energy = 0.0;    ///< [J] the most the CoM reference's kinetic + potential energy rises
  double peak_power = 0.0;    ///< [W] the largest reference power (swing lift + CoM)
  double leg_mass = 0.0;      ///< [kg] the heavier leg (bodies below the hip)
  /// [J], [W] what the joints' friction takes along the posture's planned paths (whole walk)
  double friction_energy = 0.0, friction_power = 0.0;
  double e_max = 0.0, e_init = 0.0, p_low = 0.0;
};

/// What friction (coulomb |qdot| + viscous qdot^2 per joint) takes along the posture task's
/// planned joint velocities over [t0, t1], sampled every dt: the energy and the peak power.
/// Zero when the timeline has no posture segments (the posture held: only feedback moves it).
void postureFrictionWork(const wbc::ReferenceTimeline& timeline, const std::string& posture_task,
                         double t0, double t1, double dt, double coulomb, double viscous,
                         TankDesign& design);

/// The energy the walk's references need from the controller's storage: each swing lifts the
/// leg's mass by the apex rise (m_leg g dz, the bound of a leg rising with its foot) and moves it
/// (1/2 m_leg v^2 at the min-jerk peak speed), the CoM reference changes the robot's kinetic
/// and potential energy (1/2 M |cdot|^2 + M g (z - z0)); the peak power is the min-jerk peak of
/// the lift (15/8 m_leg g dz / (T/2)) plus the CoM's. E_max = energy_margin (swing + CoM +
/// the whole walk's friction energy, from `timeline`'s posture when the settings give a joint
/// friction), E_init = E_max (the paper's "budget set at its maximum at the beginning of the
/// motion"), P_low = -power_margin (peak power + friction's peak); E_min is kept.
TankDesign designWalkTank(const WalkPlan& plan, const WalkSettings& walk,
                          const dynamics::Model& model, const SoleFrames& soles,
                          const wbc::ReferenceTimeline& timeline, const std::string& posture_task);

}  // namespace passid::planning
