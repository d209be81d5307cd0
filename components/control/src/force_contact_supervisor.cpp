// Force-contact scenario cycle: measurement transform, timeline, loss detection and response.
#include "passid/control/force_contact_supervisor.hpp"

#include "passid/dynamics/kinematics.hpp"

namespace passid::control {

dynamics::Vector6 wrenchAtFrame(const dynamics::SE3& oMsensor, const dynamics::SE3& oMcontact,
                                const dynamics::Vector6& sensor_wrench) {
  // sMc = oMs^-1 oMc; a force in s seen in c is sMc.actInv(f) (moment moved to c's origin).
  const dynamics::SE3 sMc = oMsensor.inverse() * oMcontact;
  const dynamics::Force f{sensor_wrench.head<3>(), sensor_wrench.tail<3>()};
  const dynamics::Force fc = sMc.actInv(f);
  dynamics::Vector6 out;
  out << fc.linear, fc.angular;
  return out;
}

namespace {

std::pair<planning::ScriptInfo, wbc::ReferenceTimeline> script(const scenario::Scenario& s, const dynamics::Model& m,
                                                     const Eigen::VectorXd& q0) {
  std::pair<planning::ScriptInfo, wbc::ReferenceTimeline> out;
  out.first = planning::buildScriptedTimeline(s, m, q0, out.second);
  return out;
}

}  // namespace

ForceContactSupervisor::ForceContactSupervisor(const scenario::Scenario& scenario,
                                               wbc::Controller& controller,
                                               const Eigen::VectorXd& q0,
                                               const std::string& wrist_frame)
    : ForceContactSupervisor(scenario, controller, script(scenario, controller.model(), q0),
                             wrist_frame) {}

ForceContactSupervisor::ForceContactSupervisor(const scenario::Scenario& scenario,
                                               wbc::Controller& controller,
                                               std::pair<planning::ScriptInfo, wbc::ReferenceTimeline> built,
                                               const std::string& wrist_frame)
    : ForceContactSupervisor(scenario, controller, std::move(built.first), std::move(built.second),
                             wrist_frame) {}

ForceContactSupervisor::ForceContactSupervisor(const scenario::Scenario& scenario,
                                               wbc::Controller& controller, planning::ScriptInfo info,
                                               wbc::ReferenceTimeline timeline,
                                               const std::string& wrist_frame)
    : scenario_(scenario),
      controller_(controller),
      timeline_(std::move(timeline)),
      detector_(scenario.contact_loss),
      info_(std::move(info)),
      data_(controller.model()) {
  const dynamics::Model& model = controller.model();
  wrist_frame_ = model.requireFrame(wrist_frame);
  const double dt = controller.settings().dt, tau = scenario.force_sensor.filter_time_constant;
  filter_gain_ = dt / (tau + dt);
  try {
    applier_.configure(controller, timeline_);
  } catch (const std::invalid_argument& e) {
    throw scenario::ScenarioError(scenario.file + (info_.walk ? ": planner.walk: " : ": planner.timeline: ") +
                        e.what());
  }
  if (info_.force_task.empty()) return;  // a walk: no tool, no force task, the timeline only
  tool_frame_ = model.requireFrame(info_.tool_frame);
  force_task_ = controller.forceTask(info_.force_task);
  if (!force_task_)
    throw scenario::ScenarioError(scenario.file + ": planner.force_task: the controller has no force task '" +
                        info_.force_task + "'");
  contact_ = controller.contact(info_.contact);
  if (!contact_)
    throw scenario::ScenarioError(scenario.file + ": planner.contact: the controller has no contact '" +
                        info_.contact + "'");
  if (!controller.task(info_.hand_task))
    throw scenario::ScenarioError(scenario.file + ": planner.hand_task: the controller has no task '" +
                        info_.hand_task + "'");
}

void ForceContactSupervisor::update(double t, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                                    const dynamics::Vector6& wrist_wrench) {
  if (force_task_ == nullptr) {  // nothing to measure or detect
    applier_.apply(controller_, timeline_, t, q);
    return;
  }
  const dynamics::Model& model = controller_.model();
  dynamics::forwardKinematics(model, data_, q);
  const dynamics::SE3 wrist = dynamics::framePlacement(model, data_, wrist_frame_);
  tool_ = dynamics::framePlacement(model, data_, tool_frame_);
  raw_wrench_ = wrenchAtFrame(wrist, tool_, wrist_wrench);
  if (first_) {
    contact_wrench_ = raw_wrench_;
    first_ = false;
  } else {
    contact_wrench_ += filter_gain_ * (raw_wrench_ - contact_wrench_);
  }
  force_task_->setMeasurement(contact_wrench_);

  bool force_active = false;
  const wbc::TaskSegment* seg = timeline_.find(info_.force_task, t);
  wbc::SegmentSample sample;
  desired_normal_ = 0.0;
  if (seg) {
    wbc::evaluate(*seg, t, sample);
    desired_normal_ = sample.x[2];
  }
  force_active = !responded_ && contact_->state() == wbc::Contact::State::Active &&
                 controller_.forceTaskActive(info_.force_task);
  const bool lost = detector_.update(t, force_active, desired_normal_, contact_wrench_[2], tool_.p,
                                     tool_.R.col(2));
  if (lost && !responded_) {
    responded_ = true;
    timeline_.add(
        wbc::TimelineEvent{t, wbc::TimelineEvent::DeactivateForceTask, info_.force_task, 0.0});
    timeline_.add(wbc::TimelineEvent{t, wbc::TimelineEvent::RemoveContact, info_.contact,
                                     scenario_.response.release_duration});
    if (scenario_.response.hold_hand) {
      Eigen::Matrix<double, 6, 1> hold;
      hold << tool_.p, Eigen::Vector3d::Zero();
      wbc::TaskSegment s = wbc::constant(info_.hand_task, t, hold);
      s.base_rotation = Eigen::Quaterniond(tool_.R);
      timeline_.add(s);
      timeline_.add(wbc::TimelineEvent{t, wbc::TimelineEvent::ActivateTask, info_.hand_task, 0.0});
    }
  }
  applier_.apply(controller_, timeline_, t, q);
  if (!controller_.forceTaskActive(info_.force_task)) desired_normal_ = 0.0;
}

}  // namespace passid::control
