// The walk section of a scenario (planner.walk): the walking pattern generator's parameters.
#pragma once

#include <Eigen/Core>
#include <string>

namespace passid::scenario {

/// planner.walk.preview: Kajita et al. 2003's ZMP preview control on the cart-table model
/// (planning/zmp_preview.hpp): the model sampled at dt, previewing `horizon`.
struct PreviewSettings {
  double dt = 0.005;         ///< [s] sampling of the model
  double horizon = 1.6;      ///< [s] preview
  double com_height = 0.87;  ///< [m] z_c above the ZMP plane (set from the robot at planning)
  double gravity = 9.81;     ///< [m/s^2]
  double q_zmp = 1.0;        ///< Q, weight of the ZMP error
  double r_jerk = 1e-6;      ///< R, weight of the jerk
};

/// planner.walk.tank_design: off, the controller's tank is used as configured (the paper's
/// 5 J / -1 W); on, E_max, E_init and P_low come from the walk's references
/// (planning/tank_design.hpp) and travel with the plan.
struct TankDesignSettings {
  bool enabled = false;
  double energy_margin = 3.0;  ///< E_max = energy_margin * the largest energy one step draws
  double power_margin = 2.0;   ///< P_low = -power_margin * the largest power the references ask
  /// The joints' identified friction (every joint): the energy the motors lose to it along the
  /// posture's planned joint paths leaves the controller for good, so the tank is given it
  /// (times energy_margin) on top of the per-step budget. 0: none (an ideal robot).
  double joint_coulomb = 0.0;  ///< [N.m]
  double joint_viscous = 0.0;  ///< [N.m.s/rad]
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
  /// planner.walk.posture: true ("plan"), the posture reference follows the walk (whole-body
  /// IK of the CoM and soles, planning/walk_posture.hpp); false ("initial"), it holds q0's
  /// joints (the paper's half-sitting regularisation).
  bool posture_follows_plan = true;
};

}  // namespace passid::scenario
