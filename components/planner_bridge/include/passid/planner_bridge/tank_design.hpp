// The energy tank of a walk designed from its reference trajectories (the paper's Sec. VI-B/VII).
#pragma once

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "passid/dynamics/model.hpp"
#include "passid/planner_bridge/scenario.hpp"
#include "passid/planner_bridge/walk_plan.hpp"

namespace passid::planner_bridge {

/// planner.walk.tank_design: off, the controller's tank is used as configured (the paper's
/// 5 J / -1 W); on, E_max, E_init and P_low come from designWalkTank.
struct TankDesignSettings {
  bool enabled = false;
  double energy_margin = 3.0;  ///< E_max = energy_margin * the largest energy one step draws
  double power_margin = 2.0;   ///< P_low = -power_margin * the largest power the references ask
};

/// What the references ask of the tank, and the tank that pays it.
struct TankDesign {
  double swing_energy = 0.0;  ///< [J] the most lifting and moving one swing leg takes
  double com_energy = 0.0;    ///< [J] the most the CoM reference's kinetic + potential energy rises
  double peak_power = 0.0;    ///< [W] the largest reference power (swing lift + CoM)
  double leg_mass = 0.0;      ///< [kg] the heavier leg (bodies below the hip)
  double e_max = 0.0, e_init = 0.0, p_low = 0.0;
};

/// The energy the walk's references need from the controller's storage: each swing lifts the
/// leg's mass by the apex rise (m_leg g dz, the bound of a leg rising with its foot) and moves it
/// (1/2 m_leg v^2 at the min-jerk peak speed), the CoM reference changes the robot's kinetic
/// and potential energy (1/2 M |cdot|^2 + M g (z - z0)); the peak power is the min-jerk peak of
/// the lift (15/8 m_leg g dz / (T/2)) plus the CoM's. E_max = energy_margin (swing + CoM),
/// E_init = E_max (the paper's "budget set at its maximum at the beginning of the motion"),
/// P_low = -power_margin * peak power; E_min is kept.
TankDesign designWalkTank(const WalkPlan& plan, const WalkSettings& walk,
                          const dynamics::Model& model, const Eigen::VectorXd& q0,
                          const TankDesignSettings& settings, const std::string& left_frame,
                          const std::string& right_frame);

/// planner.walk.tank_design (optional; ScenarioError names a bad field).
TankDesignSettings parseTankDesign(const Scenario& scenario);

/// The controller configuration a scenario runs: s.controller, with a walk's designed tank when
/// planner.walk.tank_design.enabled (then *design, when given, says what was designed).
YAML::Node scenarioControllerNode(const Scenario& scenario, const dynamics::Model& model,
                                  const Eigen::VectorXd& q0, TankDesign* design = nullptr);

}  // namespace passid::planner_bridge
