// The controller a scenario runs and its supervisor, built together from one plan of the script.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "passid/dynamics/model.hpp"
#include "passid/control/force_contact_supervisor.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/planning/tank_design.hpp"
#include "passid/wbc/controller.hpp"

namespace passid::control {

struct ScenarioController {
  std::unique_ptr<wbc::Controller> controller;
  std::unique_ptr<ForceContactSupervisor> supervisor;  ///< drives `controller`
  bool tank_designed = false;  ///< planner.walk.tank_design.enabled: `tank` replaced the file's
  planning::TankDesign tank;
};

/// The soles of the foot contacts (planner.walk.contacts, left_foot/right_foot by default) and
/// their references, resolved once: a walk's plan trajectories (the foot tasks, which the
/// timeline writes every cycle, active or not), otherwise the contacts' hold. Allocation-free.
class SoleTracker {
 public:
  SoleTracker(wbc::Controller& controller, const planning::ScriptInfo& info);
  /// After Controller::step (its kinematics): world positions, NaN for a missing contact.
  void read(const wbc::Controller& controller, std::array<Eigen::Vector3d, 2>& position,
            std::array<Eigen::Vector3d, 2>& reference) const;

 private:
  std::array<int, 2> frame_{-1, -1};
  std::array<const wbc::SE3Task*, 2> reference_{nullptr, nullptr};
};

/// Plans the script once from q0 (buildScriptedTimeline: a walk's footsteps, CoM and terrain),
/// builds the controller from the scenario's controller section, with a walk's tank designed
/// from that plan when planner.walk.tank_design.enabled (designWalkTank), and the supervisor on
/// the same timeline. `wrist_frame` is the F/T sensor frame. Errors: ScenarioError,
/// wbc::ConfigError.
ScenarioController buildScenarioController(const scenario::Scenario& scenario, const dynamics::Model& model,
                                           const Eigen::VectorXd& q0,
                                           const std::string& wrist_frame);

}  // namespace passid::control
