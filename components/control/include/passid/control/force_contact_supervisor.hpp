// One control cycle of the force-contact scenario around a wbc::Controller: wrist F/T to the
// contact frame, the timeline, contact-loss detection and the response to it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"
#include "passid/dynamics/spatial.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/planning/scripted_timeline.hpp"
#include "passid/wbc/contact_loss_detector.hpp"
#include "passid/wbc/controller.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid::control {

/// Wrench [f; n] measured at frame `sensor` (in its axes) -> the same wrench at and in frame
/// `contact` (both world placements).
dynamics::Vector6 wrenchAtFrame(const dynamics::SE3& oMsensor, const dynamics::SE3& oMcontact,
                                const dynamics::Vector6& sensor_wrench);

/// Drives a controller through a scenario. Call update() each cycle before Controller::step.
/// Built to allocate nothing after construction (fixed-capacity timeline, short names); the
/// applier's part is counted in tests/unit/force_scenario/test_timeline_allocation.cpp.
class ForceContactSupervisor {
 public:
  /// Builds the timeline from the scenario (planner section) and binds it to `controller`.
  /// `wrist_frame` is the F/T sensor frame (e.g. wrist_left_ft_link).
  ForceContactSupervisor(const scenario::Scenario& scenario, wbc::Controller& controller,
                         const Eigen::VectorXd& q0, const std::string& wrist_frame);
  /// The same with the script already built (buildScriptedTimeline into `timeline`, whose
  /// capacity is kept): a caller that needs the script first plans only once.
  ForceContactSupervisor(const scenario::Scenario& scenario, wbc::Controller& controller, planning::ScriptInfo info,
                         wbc::ReferenceTimeline timeline, const std::string& wrist_frame);

  /// One cycle at time t with the robot state (q, v) and the wrist F/T reading (sensor frame,
  /// environment on the robot): sets the force task's measurement, runs the detector; on a
  /// loss appends the response to the timeline (force task off, contact released over
  /// response.release_duration, hand task on at the current hand placement); applies the
  /// timeline at t. The wrench is low-pass filtered (scenario force_sensor) first.
  void update(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
              const dynamics::Vector6& wrist_wrench);

  const planning::ScriptInfo& info() const { return info_; }
  const wbc::ReferenceTimeline& timeline() const { return timeline_; }
  wbc::ReferenceTimeline& timeline() { return timeline_; }
  const wbc::ContactLossDetector& detector() const { return detector_; }
  /// The last measured contact wrench (contact frame, filtered as force_sensor says) and the
  /// desired normal force (0 while the force task is off).
  const dynamics::Vector6& contactWrench() const { return contact_wrench_; }
  /// The same before the filter.
  const dynamics::Vector6& rawContactWrench() const { return raw_wrench_; }
  double desiredNormalForce() const { return desired_normal_; }
  /// World placement of the tool frame at the last update.
  const dynamics::SE3& toolPlacement() const { return tool_; }

 private:
  ForceContactSupervisor(const scenario::Scenario& scenario, wbc::Controller& controller,
                         std::pair<planning::ScriptInfo, wbc::ReferenceTimeline> built,
                         const std::string& wrist_frame);

  const scenario::Scenario& scenario_;
  wbc::Controller& controller_;
  wbc::ReferenceTimeline timeline_;
  wbc::ReferenceApplier applier_;
  wbc::ContactLossDetector detector_;
  planning::ScriptInfo info_;
  dynamics::Data data_;
  int wrist_frame_ = -1, tool_frame_ = -1;
  wbc::ForceTask* force_task_ = nullptr;  // null: no force task (a walk), the timeline only
  const wbc::Contact* contact_ = nullptr;
  bool responded_ = false;
  dynamics::Vector6 contact_wrench_ = dynamics::Vector6::Zero(), raw_wrench_ = contact_wrench_;
  double filter_gain_ = 1.0;
  bool first_ = true;
  double desired_normal_ = 0.0;
  dynamics::SE3 tool_;
};

}  // namespace passid::control
