// The per-cycle supervision of a plan around a wbc::Controller: wrist F/T to the contact frame,
// the plan's timeline, contact-loss detection and the response to a loss.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"
#include "passid/dynamics/spatial.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/wbc/contact_loss_detector.hpp"
#include "passid/wbc/controller.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid::control {

/// Wrench [f; n] measured at frame `sensor` (in its axes) -> the same wrench at and in frame
/// `contact` (both world placements).
dynamics::Vector6 wrenchAtFrame(const dynamics::SE3& oMsensor, const dynamics::SE3& oMcontact,
                                const dynamics::Vector6& sensor_wrench);

/// What the supervisor keys on: the scenario's names (planner section) and its controller
/// section's contact-loss detection, response and force-sensor filter.
struct SupervisorSettings {
  std::string source;  ///< the scenario file, named in errors
  /// The hand contact and its force task; force_task empty: no force contact (a walk), the
  /// supervisor only applies the plan.
  std::string tool_frame, hand_task, contact, force_task;
  std::string wrist_frame;  ///< the F/T sensor's frame (robot_description's wrench_frames)
  wbc::ContactLossParameters contact_loss;
  scenario::LossResponse response;
  double filter_time_constant = 0.02;  ///< [s] first-order low-pass of the contact wrench
  scenario::PlanPacing pacing;         ///< the plan's time against the controller's

  static SupervisorSettings fromScenario(const scenario::Scenario& scenario,
                                         const std::string& wrist_frame);
};

/// Drives a controller through a plan. Call update() each cycle before Controller::step.
/// Allocates nothing after construction and adoption (fixed-capacity timeline, short names).
class ForceContactSupervisor {
 public:
  /// Resolves the frames, the force task and the contact (scenario::ScenarioError naming the
  /// field when the controller has none of that name). The timeline is empty until adopt().
  ForceContactSupervisor(const SupervisorSettings& settings, wbc::Controller& controller);

  /// Replaces the timeline by `plan`'s (its capacity kept) and binds it to the controller;
  /// returns "" or why the plan does not fit the controller (then nothing changed). Between
  /// cycles: it allocates.
  std::string adopt(const wbc::ReferenceTimeline& plan);

  /// One cycle at time t with the robot state (q, v) and the wrist F/T reading (sensor frame,
  /// environment on the robot): advances the plan's time (pacing: at the rate of the tank's
  /// beta gamma of the last step, low-passed), sets the force task's measurement, runs the
  /// detector (in the controller's time); on a loss appends the response to the timeline (force
  /// task off, contact released over response.release_duration, hand task on at the current
  /// hand placement); applies the timeline at the plan's time. The wrench is low-pass filtered
  /// (filter_time_constant) first.
  void update(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
              const dynamics::Vector6& wrist_wrench);

  const SupervisorSettings& settings() const { return settings_; }
  const wbc::ReferenceTimeline& timeline() const { return timeline_; }
  const wbc::ContactLossDetector& detector() const { return detector_; }
  /// The last measured contact wrench (contact frame, filtered) and the desired normal force
  /// (0 while the force task is off).
  const dynamics::Vector6& contactWrench() const { return contact_wrench_; }
  /// The same before the filter.
  const dynamics::Vector6& rawContactWrench() const { return raw_wrench_; }
  double desiredNormalForce() const { return desired_normal_; }
  /// The plan's time at the last update and the rate it runs at (1 without pacing).
  double planTime() const { return plan_time_; }
  double planRate() const { return plan_rate_; }
  /// World placement of the tool frame at the last update.
  const dynamics::SE3& toolPlacement() const { return tool_; }

 private:
  SupervisorSettings settings_;
  wbc::Controller& controller_;
  wbc::ReferenceTimeline timeline_;
  wbc::ReferenceApplier applier_;
  wbc::ContactLossDetector detector_;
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
  double plan_time_ = 0.0, plan_rate_ = 1.0;
  double last_t_ = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no update yet
};

}  // namespace passid::control
