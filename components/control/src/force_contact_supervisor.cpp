// Plan supervision: measurement transform, timeline, loss detection and response.
#include "passid/control/force_contact_supervisor.hpp"

#include <algorithm>
#include <cmath>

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

SupervisorSettings SupervisorSettings::fromScenario(const scenario::Scenario& s,
                                                    const std::string& wrist_frame) {
  SupervisorSettings out;
  out.source = s.file;
  if (!s.walk) {
    out.tool_frame = s.script.tool_frame;
    out.hand_task = s.script.hand_task;
    out.contact = s.script.contact;
    out.force_task = s.script.force_task;
  }
  out.wrist_frame = wrist_frame;
  out.contact_loss = s.contact_loss;
  out.response = s.response;
  out.filter_time_constant = s.force_sensor.filter_time_constant;
  out.pacing = s.pacing;
  return out;
}

ForceContactSupervisor::ForceContactSupervisor(const SupervisorSettings& settings,
                                               wbc::Controller& controller)
    : settings_(settings),
      controller_(controller),
      detector_(settings.contact_loss),
      data_(controller.model()) {
  const dynamics::Model& model = controller.model();
  wrist_frame_ = model.requireFrame(settings_.wrist_frame);
  const double dt = controller.settings().dt, tau = settings_.filter_time_constant;
  filter_gain_ = dt / (tau + dt);
  if (settings_.force_task.empty()) return;  // a walk: no tool, no force task, the plan only
  const std::string& file = settings_.source;
  if (!model.frameId(settings_.tool_frame))
    throw scenario::ScenarioError(file + ": planner.tool_frame: no frame named '" +
                                  settings_.tool_frame + "'");
  tool_frame_ = model.requireFrame(settings_.tool_frame);
  force_task_ = controller.forceTask(settings_.force_task);
  if (!force_task_)
    throw scenario::ScenarioError(file +
                                  ": planner.force_task: the controller has no force task '" +
                                  settings_.force_task + "'");
  contact_ = controller.contact(settings_.contact);
  if (!contact_)
    throw scenario::ScenarioError(file + ": planner.contact: the controller has no contact '" +
                                  settings_.contact + "'");
  if (!controller.task(settings_.hand_task))
    throw scenario::ScenarioError(file + ": planner.hand_task: the controller has no task '" +
                                  settings_.hand_task + "'");
}

std::string ForceContactSupervisor::adopt(const wbc::ReferenceTimeline& plan) {
  try {
    wbc::ReferenceApplier probe;  // the plan's names and sizes against this controller
    probe.configure(controller_, plan);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (plan.segments().size() > timeline_.segmentCapacity() ||
      plan.events().size() > timeline_.eventCapacity())
    return "the plan has " + std::to_string(plan.segments().size()) + " segments and " +
           std::to_string(plan.events().size()) + " events, more than the controller's timeline";
  timeline_.clear();
  for (const auto& s : plan.segments()) timeline_.add(s);
  for (const auto& e : plan.events()) timeline_.add(e);
  applier_.configure(controller_, timeline_);
  return "";
}

void ForceContactSupervisor::update(double t, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                                    const dynamics::Vector6& wrist_wrench) {
  // A gap in the state stream (the controller did not run; the plant went on without it): the
  // filtered wrench and the force task's integral describe the contact before the gap, not now.
  const bool gap = detector_.isGap(t);  // the detector's rule (it is updated below)
  // The plan's time runs at the rate the tank lets the tasks act (beta gamma of the last step,
  // first-order filtered): a plan the tank cannot pay waits for it. Without pacing it is t.
  if (!settings_.pacing.enabled || std::isnan(last_t_)) {
    plan_time_ = t;
    plan_rate_ = 1.0;
  } else {
    const double dt = std::max(0.0, t - last_t_);
    const wbc::TankTelemetry& tk = controller_.output().tank;
    const double target = std::clamp(tk.beta * tk.gamma, 0.0, 1.0);
    plan_rate_ += std::min(1.0, dt / settings_.pacing.time_constant) * (target - plan_rate_);
    plan_time_ += plan_rate_ * dt;
  }
  last_t_ = t;
  const double tp = plan_time_;
  const wbc::Pace pace{plan_rate_, t};
  if (force_task_ == nullptr) {  // nothing to measure or detect
    applier_.apply(controller_, timeline_, tp, q, pace);
    return;
  }
  const dynamics::Model& model = controller_.model();
  dynamics::forwardKinematics(model, data_, q);
  const dynamics::SE3 wrist = dynamics::framePlacement(model, data_, wrist_frame_);
  tool_ = dynamics::framePlacement(model, data_, tool_frame_);
  raw_wrench_ = wrenchAtFrame(wrist, tool_, wrist_wrench);
  if (gap) force_task_->resetIntegral();
  if (first_ || gap) {
    contact_wrench_ = raw_wrench_;
    first_ = false;
  } else {
    contact_wrench_ += filter_gain_ * (raw_wrench_ - contact_wrench_);
  }
  force_task_->setMeasurement(contact_wrench_);

  const wbc::TaskSegment* seg = timeline_.find(settings_.force_task, tp);
  wbc::SegmentSample sample;
  desired_normal_ = 0.0;
  if (seg) {
    wbc::evaluate(*seg, tp, sample);
    desired_normal_ = sample.x[2];
  }
  const bool force_active = !responded_ && contact_->state() == wbc::Contact::State::Active &&
                            controller_.forceTaskActive(settings_.force_task);
  const bool lost = detector_.update(t, force_active, desired_normal_, contact_wrench_[2], tool_.p,
                                     tool_.R.col(2));
  if (lost && !responded_) {
    responded_ = true;
    timeline_.add(
        wbc::TimelineEvent{tp, wbc::TimelineEvent::DeactivateForceTask, settings_.force_task, 0.0});
    timeline_.add(wbc::TimelineEvent{tp, wbc::TimelineEvent::RemoveContact, settings_.contact,
                                     settings_.response.release_duration});
    if (settings_.response.hold_hand) {
      Eigen::Matrix<double, 6, 1> hold;
      hold << tool_.p, Eigen::Vector3d::Zero();
      wbc::TaskSegment s = wbc::constant(settings_.hand_task, tp, hold);
      s.base_rotation = Eigen::Quaterniond(tool_.R);
      timeline_.add(s);
      timeline_.add(
          wbc::TimelineEvent{tp, wbc::TimelineEvent::ActivateTask, settings_.hand_task, 0.0});
    }
  }
  applier_.apply(controller_, timeline_, tp, q, pace);
  if (!controller_.forceTaskActive(settings_.force_task)) desired_normal_ = 0.0;
}

}  // namespace passid::control
