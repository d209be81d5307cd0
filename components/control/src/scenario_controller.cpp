// buildScenarioController: one plan of the script for the controller's tank and the supervisor.
#include "passid/control/scenario_controller.hpp"

#include <limits>

#include "passid/dynamics/kinematics.hpp"
#include "passid/planning/scripted_timeline.hpp"
#include "passid/wbc/controller_config.hpp"

namespace passid::control {

SoleTracker::SoleTracker(wbc::Controller& controller, const planning::ScriptInfo& info) {
  const planning::WalkSettings& w = info.walk_settings;
  const std::string* contact[2] = {&w.left_contact, &w.right_contact};
  const std::string* task[2] = {&w.left_task, &w.right_task};
  for (int k = 0; k < 2; ++k) {
    const wbc::Contact* sole = controller.contact(*contact[k]);
    if (!sole) continue;
    frame_[k] = sole->frame();
    reference_[k] = &sole->motionTask();
    if (info.walk)
      if (const auto* t = dynamic_cast<const wbc::SE3Task*>(controller.task(*task[k])))
        reference_[k] = t;
  }
}

void SoleTracker::read(const wbc::Controller& c, std::array<Eigen::Vector3d, 2>& position,
                       std::array<Eigen::Vector3d, 2>& reference) const {
  for (int k = 0; k < 2; ++k) {
    position[k] = reference[k] =
        Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    if (frame_[k] < 0) continue;
    position[k] = dynamics::framePlacement(c.model(), c.data(), frame_[k]).p;
    reference[k] = reference_[k]->referencePlacement().p;
  }
}

ScenarioController buildScenarioController(const scenario::Scenario& s, const dynamics::Model& model,
                                           const Eigen::VectorXd& q0,
                                           const std::string& wrist_frame) {
  ScenarioController out;
  wbc::ReferenceTimeline timeline;
  planning::ScriptInfo info = planning::buildScriptedTimeline(s, model, q0, timeline);
  YAML::Node config = s.controller;
  if (info.walk && info.walk_settings.tank_design.enabled) {
    out.tank = planning::designWalkTank(info.walk_plan, info.walk_settings, model,
                              planning::soleFrames(s, info.walk_settings, model));
    out.tank_designed = true;
    config = YAML::Clone(s.controller);
    config["tank"]["e_max"] = out.tank.e_max;
    config["tank"]["e_init"] = out.tank.e_init;
    config["tank"]["p_low"] = out.tank.p_low;
  }
  out.controller = wbc::buildControllerFromYamlNode(model, config, q0, s.controller_source);
  out.supervisor = std::make_unique<ForceContactSupervisor>(s, *out.controller, std::move(info),
                                                            std::move(timeline), wrist_frame);
  return out;
}

}  // namespace passid::control
