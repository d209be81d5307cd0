// ControlCycle: the controller built from the robot description and the plan, one cycle per state.
#include "passid/control/control_cycle.hpp"

#include <chrono>
#include <limits>
#include <stdexcept>

#include "passid/dynamics/urdf_loader.hpp"
#include "passid/wbc/controller_config.hpp"

namespace passid::control {

ControlCycle::ControlCycle(const scenario::Scenario& scenario, const RobotDescription& robot,
                           Settings settings)
    : scenario_(scenario), settings_(std::move(settings)) {
  model_ = std::make_unique<dynamics::Model>(dynamics::buildModelFromUrdfString(robot.urdf));
  const dynamics::Model& m = *model_;
  if (static_cast<int>(robot.joint_names.size()) != m.nj)
    throw std::runtime_error("robot_description has " + std::to_string(robot.joint_names.size()) +
                             " joints, the model " + std::to_string(m.nj));
  for (int i = 0; i < m.nj; ++i)
    if (robot.joint_names[static_cast<size_t>(i)] != m.joint_names[static_cast<size_t>(i)])
      throw std::runtime_error("robot_description joint " + std::to_string(i) + " is '" +
                               robot.joint_names[static_cast<size_t>(i)] + "', the model's '" +
                               m.joint_names[static_cast<size_t>(i)] + "'");
  for (std::size_t k = 0; k < robot.force_torque.size(); ++k)
    if (robot.force_torque[k].name == settings_.wrist_sensor) {
      wrist_index_ = static_cast<int>(k);
      wrist_frame_ = robot.force_torque[k].frame;
    }
  if (wrist_index_ < 0)
    throw std::runtime_error("robot_description has no F/T sensor '" + settings_.wrist_sensor +
                             "'");
  if (robot.initial_q.size() != m.nq)
    throw std::runtime_error("robot_description has no initial configuration of size nq");
  q_initial_ = robot.initial_q;
  const config::Node& file = scenario_.controller;
  if (file["state_source"].choice({"estimator", "ground_truth"}, 0) == 0) {
    std::vector<std::string> sensors;
    for (const auto& ft : robot.force_torque) sensors.push_back(ft.name);
    if (sensors.size() > static_cast<std::size_t>(PlantState::kMaxWrenches))
      throw std::runtime_error("robot_description has more than " +
                               std::to_string(PlantState::kMaxWrenches) + " F/T sensors");
    estimator_.emplace(m, estimation::EstimatorSettings::fromConfig(file["estimator"]), sensors);
    estimator_->reset(q_initial_);
  }
  // names for the status, from the merged controller configuration
  for (const config::Node& t : scenario_.controller["tasks"].items())
    task_names_.push_back(t["name"].text());
  for (const config::Node& c : scenario_.controller["contacts"].items())
    contact_names_.push_back(c["name"].text());
  state_.q = Eigen::VectorXd::Zero(m.nq);
  state_.v = Eigen::VectorXd::Zero(m.nv);
  state_.tau_measured = Eigen::VectorXd::Zero(m.nj);
  ramps_.settings = settings_.ramps;
  events_.reserve(8);
}

ControlCycle::~ControlCycle() = default;

void ControlCycle::receive(wbc::Plan plan) {
  auto p = std::make_unique<wbc::Plan>(std::move(plan));
  std::lock_guard<std::mutex> lock(plan_mutex_);
  pending_ = std::move(p);
  received_ = true;
}

bool ControlCycle::hasPlan() const {
  std::lock_guard<std::mutex> lock(plan_mutex_);
  return received_;
}

void ControlCycle::build(const Eigen::VectorXd& q0) {
  {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    if (pending_) current_ = std::move(pending_);
  }
  // Built apart before anything replaces the running controller: a failure leaves it as it was.
  config::Node config = scenario_.controller;
  if (current_ && current_->tank) {  // the plan's tank budget replaces the file's
    config = scenario_.controller.clone();
    if (!config["tank"].isMap()) config.set("tank", config::Node::emptyMap(config.file()));
    config::Node tank = config["tank"];
    tank.set("e_max", current_->tank->e_max);
    tank.set("e_init", current_->tank->e_init);
    tank.set("p_low", current_->tank->p_low);
  }
  auto controller = wbc::buildControllerFromConfig(*model_, config, q0);
  auto supervisor = std::make_unique<ForceContactSupervisor>(
      SupervisorSettings::fromScenario(scenario_, wrist_frame_), *controller);
  if (current_) {
    const std::string why = supervisor->adopt(current_->timeline);
    if (!why.empty())
      throw scenario::ScenarioError(scenario_.file + ": plan " + std::to_string(current_->id) +
                                    ": " + why);
  }
  supervisor_.reset();
  controller_ = std::move(controller);
  supervisor_ = std::move(supervisor);
  // resolved once per build: the status is filled every cycle
  com_task_ = dynamic_cast<const wbc::ComTask*>(controller_->task("com"));
  contacts_.clear();
  for (const auto& n : contact_names_)
    if (const wbc::Contact* c = controller_->contact(n); c != nullptr) contacts_.push_back(c);
  soles_.emplace(*controller_, scenario_.walk ? *scenario_.walk : scenario::WalkSettings{},
                 scenario_.walk.has_value());
  ramps_.configure(*controller_, task_names_);  // a rebuilt controller drops running ramps
}

void ControlCycle::adoptPending() {
  std::unique_lock<std::mutex> lock(plan_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !pending_ || !supervisor_) return;
  std::unique_ptr<wbc::Plan> plan = std::move(pending_);
  lock.unlock();
  const double t = state_.t;
  if (const std::string why = supervisor_->adopt(plan->timeline); !why.empty()) {
    event(t, "plan_rejected", "plan " + std::to_string(plan->id) + ": " + why);
    return;
  }
  std::string detail = "plan " + std::to_string(plan->id);
  if (plan->tank) {
    // A running tank keeps its energy: the budget's E_max and P_low apply from now on.
    wbc::TankParameters p = controller_->tank().parameters();
    p.e_max = plan->tank->e_max;
    p.p_low = plan->tank->p_low;
    if (const std::string e = p.validate(); e.empty()) {
      controller_->tank().setParameters(p);
      detail +=
          ", tank E_max " + std::to_string(p.e_max) + " J, P_low " + std::to_string(p.p_low) + " W";
    } else {
      detail += ", its tank budget not applied (" + e + ")";
    }
  }
  current_ = std::move(plan);
  event(t, "plan_adopted", detail);
}

void ControlCycle::event(double t, const char* kind, std::string detail) {
  events_.push_back(Event{t, kind, std::move(detail)});
}

std::vector<ControlCycle::Event> ControlCycle::takeEvents() {
  std::vector<Event> out;
  out.swap(events_);
  events_.reserve(8);
  return out;
}

const wbc::ControllerOutput& ControlCycle::update(PlantState& s) {
  adoptPending();
  if (estimator_ && s.valid) {
    // step 0: the base from the robot's own sensors (overwrites the ground truth, if any)
    const auto t0 = std::chrono::steady_clock::now();
    s.valid = estimator_->update(s.t, s.q, s.v, s.imu, s.wrenches.data(), s.n_wrenches);
    estimator_us_ =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  if (cycles_ == 0 && s.valid && settings_.rebuild_away_from_initial &&
      (s.q - q_initial_).norm() > 1e-3) {
    // started (or restarted) in mid-run: the contacts and references start from this state
    try {
      const auto t0 = std::chrono::steady_clock::now();
      build(s.q);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      event(s.t, "rebuilt",
            "the first state is not the plant's initial configuration (built in " +
                std::to_string(static_cast<int>(ms)) + " ms)");
    } catch (const std::exception& e) {
      // keep the controller built at the initial state
      event(s.t, "rebuild_failed", e.what());
    }
  }
  if (!s.valid || s.t < last_t_) {
    // hold the last good torque (the controller's BadState path)
    s.q.setConstant(std::numeric_limits<double>::quiet_NaN());
  } else {
    last_t_ = s.t;
    ramps_.advance(s.t);  // gain ramps: this cycle's gains, before the step
    supervisor_->update(s.t, s.q, s.v,
                        wrist_index_ < s.n_wrenches
                            ? s.wrenches[static_cast<std::size_t>(wrist_index_)]
                            : dynamics::Vector6::Zero().eval());
  }
  base_q_ = s.q.head<7>();
  base_v_ = s.v.head<6>();
  if (s.has_torque) controller_->setMeasuredTorque(s.tau_measured);
  const wbc::ControllerOutput& out = controller_->step(s.t, s.q, s.v);
  ++cycles_;
  if (ramps_.anyFinished())
    for (auto& line : ramps_.takeFinished()) event(s.t, "gain_ramp_done", std::move(line));
  if (supervisor_->detector().gaps() != gaps_reported_) {
    // a hole in the state stream (README.md, "A gap in the state stream")
    gaps_reported_ = supervisor_->detector().gaps();
    const wbc::ContactLossParameters& p = supervisor_->detector().parameters();
    event(s.t, "state_gap",
          "no state for " +
              std::to_string(static_cast<int>(supervisor_->detector().lastGap() * 1e3)) +
              " ms; the contact-loss force test waits " + std::to_string(p.gap_settle) + " s");
  }
  if (supervisor_->detector().lost() && !loss_reported_) {
    loss_reported_ = true;
    event(s.t, "contact_lost", supervisor_->detector().reason());
  }
  return out;
}

const wbc::ControllerOutput& ControlCycle::cycle(PlantPort& port) {
  port.read(state_);
  const wbc::ControllerOutput& out = update(state_);
  port.write(out);
  return out;
}

void ControlCycle::telemetry(CycleTelemetry& out) const {
  const ForceContactSupervisor& sup = *supervisor_;
  out.force_desired = sup.desiredNormalForce();
  out.force_measured = sup.contactWrench()[2];
  out.force_raw = sup.rawContactWrench()[2];
  out.force_task_active = controller_->forceTaskActive(sup.settings().force_task);
  out.contact_lost = sup.detector().lost();
  out.plan_time = sup.planTime();
  out.plan_rate = sup.planRate();
  out.com = controller_->data().com;
  out.com_reference = com_task_
                          ? com_task_->referencePosition()
                          : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  out.tool_position = sup.toolPlacement().p;
  soles_->read(*controller_, out.sole, out.sole_reference);
  out.base_q = base_q_;
  out.base_v = base_v_;
  out.base_estimated = estimator_.has_value();
  out.estimator_us = estimator_us_;
}

}  // namespace passid::control
