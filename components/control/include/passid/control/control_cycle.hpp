// The one control cycle of passid (DDS-free): plan adoption, the supervisor, gain ramps, the
// bad-state path and the controller step, behind a plant port.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "passid/control/force_contact_supervisor.hpp"
#include "passid/control/gain_ramps.hpp"
#include "passid/control/plant_port.hpp"
#include "passid/control/sole_tracker.hpp"
#include "passid/dynamics/model.hpp"
#include "passid/estimation/base_estimator.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/wbc/controller.hpp"
#include "passid/wbc/plan.hpp"

namespace passid::control {

/// The robot as the plant describes it (robot_description): what the controller is built on.
struct RobotDescription {
  std::string urdf;                      ///< URDF text
  std::vector<std::string> joint_names;  ///< order of q, v and tau; must be the model's
  Eigen::VectorXd initial_q;             ///< the plant's reset configuration (nq)
  struct ForceTorque {
    std::string name, frame;  ///< sensor name, the frame its wrench is expressed in
  };
  std::vector<ForceTorque> force_torque;
};

/// What the cycle reports besides the torque, after update() (allocation-free to read).
struct CycleTelemetry {
  double force_desired = 0.0;   ///< [N] desired normal force (0 while the force task is off)
  double force_measured = 0.0;  ///< [N] the contact's normal force as the force task saw it
  double force_raw = 0.0;       ///< [N] the same before the filter
  bool force_task_active = false, contact_lost = false;
  double plan_time = 0.0, plan_rate = 1.0;              ///< the plan's time and its rate (pacing)
  Eigen::Vector3d com, com_reference, tool_position;    ///< world; NaN reference without "com"
  std::array<Eigen::Vector3d, 2> sole, sole_reference;  ///< left, right (world; NaN: none)
  /// The base the controller used (the estimate with `state_source: estimator`): position
  /// (world), quaternion xyzw, base-frame linear and angular velocity.
  Eigen::Matrix<double, 7, 1> base_q = Eigen::Matrix<double, 7, 1>::Zero();
  dynamics::Vector6 base_v = dynamics::Vector6::Zero();
  bool base_estimated = false;  ///< state_source: estimator
  double estimator_us = 0.0;    ///< [us] the estimator's time in this cycle
};

/// Owns the controller built for the robot and the plan, and runs one cycle per state:
///   0. with `state_source: estimator` (the controller file's key, the default), the base pose
///      and twist are estimated from the IMU, the encoders and the feet F/T sensors
///      (components/estimation); the state's ground-truth base is never read,
///   1. adopts a plan received since the last cycle (between cycles; a plan that does not fit
///      is refused, the one in force stays),
///   2. on the first state, away from the description's initial_q: rebuilds there (a controller
///      started or restarted in mid-run),
///   3. a state that is not usable (port says so, or time went back): the controller's BadState
///      path (NaN state: the last torque is held),
///   4. else the gain ramps advance and the supervisor applies the plan and checks the contact,
///   5. the controller step.
/// The in-process runner and the controller component both call it (one implementation).
class ControlCycle {
 public:
  struct Settings {
    std::string wrist_sensor = "left_wrist";  ///< F/T sensor of the hand contact
    GainRampSettings ramps;                   ///< runtime gain changes (gains.ramp_time, ...)
    bool rebuild_away_from_initial = true;    ///< step 2 above
  };
  /// Events of a cycle (kind, detail): rebuilt, rebuild_failed, plan_adopted, plan_rejected,
  /// contact_lost, gain_ramp_done. Collected during update(), handed out by takeEvents().
  struct Event {
    double t = 0.0;
    std::string kind, detail;
  };

  /// The model from the description's URDF; the scenario gives the controller configuration
  /// (its controller section) and the supervisor's names. Throws std::runtime_error when the
  /// description does not fit (joints, F/T sensor, initial_q).
  ControlCycle(const scenario::Scenario& scenario, const RobotDescription& robot,
               Settings settings);
  ~ControlCycle();

  /// A plan from the planner (any thread): adopted at the start of the next cycle, or by build().
  void receive(wbc::Plan plan);
  bool hasPlan() const;
  /// Builds the controller at q0 (its tank from the plan's budget when it has one) with the
  /// plan received so far; on failure (config::ConfigError, scenario::ScenarioError,
  /// std::runtime_error) the running controller stays as it was.
  void build(const Eigen::VectorXd& q0);
  bool built() const { return controller_ != nullptr; }

  /// The state object of this cycle, sized for the model (ports fill it).
  PlantState& state() { return state_; }
  /// One cycle on `state` (steps 1-5); allocation-free unless an event or an adoption happens.
  const wbc::ControllerOutput& update(PlantState& state);
  /// read, update, write: one cycle against a plant.
  const wbc::ControllerOutput& cycle(PlantPort& port);

  /// Events since the last call (allocates: call off the 1 kHz path's critical part).
  std::vector<Event> takeEvents();
  bool hasEvents() const { return !events_.empty(); }
  void telemetry(CycleTelemetry& out) const;

  const dynamics::Model& model() const { return *model_; }
  /// The base estimator (null with `state_source: ground_truth`).
  const estimation::BaseEstimator* estimator() const { return estimator_ ? &*estimator_ : nullptr; }
  wbc::Controller& controller() { return *controller_; }
  const wbc::Controller& controller() const { return *controller_; }
  const ForceContactSupervisor& supervisor() const { return *supervisor_; }
  GainRamps& ramps() { return ramps_; }
  /// Index of the hand F/T sensor in the description's force_torque (the port's wrench).
  int wristSensorIndex() const { return wrist_index_; }
  const std::vector<std::string>& taskNames() const { return task_names_; }
  const std::vector<const wbc::Contact*>& contacts() const { return contacts_; }
  long cycles() const { return cycles_; }
  unsigned planId() const { return current_ ? current_->id : 0; }
  /// The tank budget of the plan in force (none: the configured tank).
  std::optional<wbc::TankBudget> tankBudget() const {
    return current_ ? current_->tank : std::nullopt;
  }

 private:
  void adoptPending();
  void event(double t, const char* kind, std::string detail);

  scenario::Scenario scenario_;
  Settings settings_;
  std::unique_ptr<dynamics::Model> model_;
  Eigen::VectorXd q_initial_;
  std::string wrist_frame_;
  int wrist_index_ = -1;
  std::vector<std::string> task_names_, contact_names_;

  std::unique_ptr<wbc::Controller> controller_;
  std::unique_ptr<ForceContactSupervisor> supervisor_;
  std::optional<SoleTracker> soles_;
  const wbc::ComTask* com_task_ = nullptr;
  std::vector<const wbc::Contact*> contacts_;
  GainRamps ramps_;

  mutable std::mutex plan_mutex_;
  std::unique_ptr<wbc::Plan> pending_, current_;
  bool received_ = false;

  std::optional<estimation::BaseEstimator> estimator_;
  double estimator_us_ = 0.0;
  Eigen::Matrix<double, 7, 1> base_q_ = Eigen::Matrix<double, 7, 1>::Zero();
  dynamics::Vector6 base_v_ = dynamics::Vector6::Zero();

  PlantState state_;
  double last_t_ = -1e300;
  long cycles_ = 0;
  bool loss_reported_ = false;
  long gaps_reported_ = 0;  // the detector's stream gaps reported as state_gap events
  std::vector<Event> events_;
};

}  // namespace passid::control
