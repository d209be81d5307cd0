// ControllerComponent: DDS in and out around control::ControlCycle, on the state's DDS thread.
#include "passid/controller/controller_component.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>

#include "passid/controller/controller_parameters.hpp"
#include "passid/dds/batch_slots.hpp"
#include "passid/dds/batch_writer.hpp"
#include "passid/dds/event_writer.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/wbc_messages/reference_messages.hpp"
#include "passid/wbc_messages/state_messages.hpp"
#include "passid_msgs/BatchesPubSubTypes.h"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ReferencesPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace passid::controller {

namespace topics = dds::topics;
using Clock = std::chrono::steady_clock;
/// [s] of plant time a state may lead the stream by beyond twice the wall time since the last
/// one, and a reordering may lag it by (README.md, "Untrusted states").
constexpr double kPlausibleLead = 1.0;

struct ControllerComponent::Dds {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Writer<msg::JointCommandPubSubType>> command;
  std::unique_ptr<dds::Writer<msg::TankStatePubSubType>> tank;
  std::unique_ptr<dds::Writer<msg::ControllerStatusPubSubType>> status;
  std::unique_ptr<dds::EventWriter> events;
  std::unique_ptr<dds::Reader<msg::RobotDescriptionPubSubType>> description;
  std::unique_ptr<dds::Reader<msg::ReferencesPubSubType>> references;
  std::unique_ptr<dds::Reader<msg::RobotStatePubSubType>> state;
  msg::JointCommand command_msg;
  msg::TankState tank_msg;
  msg::ControllerStatus status_msg;
  msg::RobotDescription description_msg;
  wbc_messages::PlanAssembler assembler;
  std::mutex description_mutex;
  // controller_batch: each computed cycle's command, tank and status, topics::kTelemetryBatch
  // cycles at a time (idl/Batches.idl)
  std::unique_ptr<dds::BatchWriter<msg::ControllerBatchPubSubType>> batch;
  std::unique_ptr<dds::BatchSlots<msg::JointCommand>> batch_commands;
  std::unique_ptr<dds::BatchSlots<msg::TankState>> batch_tanks;
  std::unique_ptr<dds::BatchSlots<msg::ControllerStatus>> batch_statuses;

  /// This cycle's command, tank and status into the batch; written when full or at `run_end`.
  void batchCycle(bool run_end) {
    batch_commands->append(command_msg);
    batch_tanks->append(tank_msg);
    batch_statuses->append(status_msg);
    if (run_end || batch_commands->size() >= static_cast<std::size_t>(topics::kTelemetryBatch))
      flushBatch();
  }
  /// Writes the cycles batched since the last batch, if any; `last`: also when none, the
  /// stream's clean end.
  void flushBatch(bool last = false) {
    if (!batch->send(batch_commands->size(), last)) return;
    batch_commands->clear();
    batch_tanks->clear();
    batch_statuses->clear();
  }
};

/// The plant as the control cycle sees it over DDS: the RobotState being handled in, the
/// JointCommand for its seq out.
class ControllerComponent::Port : public control::PlantPort {
 public:
  Port(Dds& dds, int nj, bool ground_truth_base)
      : dds_(dds), nj_(nj), ground_truth_base_(ground_truth_base) {}
  const msg::RobotState* state = nullptr;

  void read(control::PlantState& s) override {
    s.t = state->t();
    s.valid = wbc_messages::stateToVectors(*state, nj_, s.q, s.v, ground_truth_base_).empty();
    s.n_wrenches = std::min<int>(state->n_wrenches(), control::PlantState::kMaxWrenches);
    for (int i = 0; i < s.n_wrenches; ++i)
      s.wrenches[static_cast<std::size_t>(i)] = wbc_messages::wrench(*state, i);
    s.imu = wbc_messages::imuReading(*state);
    s.has_torque = s.tau_measured.size() == nj_;
    for (int i = 0; i < nj_ && s.has_torque; ++i)
      s.tau_measured[i] = state->tau()[static_cast<std::size_t>(i)];
  }
  void write(const wbc::ControllerOutput& out) override {
    auto& c = dds_.command_msg;
    c.seq(state->seq());
    c.t(state->t());
    c.nj(static_cast<uint16_t>(nj_));
    for (int i = 0; i < nj_; ++i) c.tau()[static_cast<size_t>(i)] = out.tau[i];
    c.status(static_cast<uint8_t>(out.status));
    dds_.command->write(c);
  }

 private:
  Dds& dds_;
  int nj_;
  bool ground_truth_base_;
};

void addControllerOptions(CLI::App& app, ControllerOptions& o) {
  dds::addComponentOptions(app, o.common);
  app.add_option("--set", o.overrides, "scenario override key=value (repeatable)");
  app.add_option("--wrist-sensor", o.wrist_sensor, "F/T sensor of the hand contact")
      ->capture_default_str();
  app.add_option("--start-timeout", o.start_timeout_s, "s to wait for description and plan")
      ->capture_default_str();
  app.add_option("--gain-ramp", o.gain_ramp_s,
                 "s over which runtime gain changes ramp in passive mode (gains.ramp_time)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

ControllerComponent::ControllerComponent(ControllerOptions options)
    : Component("controller"), options_(std::move(options)) {}

ControllerComponent::~ControllerComponent() {
  releaseEndpoints();
}

void ControllerComponent::releaseEndpoints() {
  // endpoints that live on the participant go first
  ready_.reset();
  parameters_.reset();
  if (dds_) {  // readers first, while the writers their callbacks use are intact
    dds_->state.reset();
    dds_->references.reset();
    dds_->description.reset();
  }
  dds_.reset();
}

void ControllerComponent::configure() {
  // the controller's configuration; the robot comes from robot_description, the plan from the
  // planner (this process plans nothing)
  scenario_ = scenario::loadScenario(options_.common.config, options_.overrides);

  dds_ = std::make_unique<Dds>();
  auto o = options_.common.dds;
  o.name = "controller";
  dds_->participant = std::make_unique<dds::Participant>(o);
  auto& p = *dds_->participant;
  dds_->events = std::make_unique<dds::EventWriter>(p, "controller");
  dds_->command = std::make_unique<dds::Writer<msg::JointCommandPubSubType>>(
      p, topics::kJointCommand, topics::kJointCommand);
  dds_->tank = std::make_unique<dds::Writer<msg::TankStatePubSubType>>(p, topics::kTankState,
                                                                       topics::kTelemetryProfile);
  dds_->status = std::make_unique<dds::Writer<msg::ControllerStatusPubSubType>>(
      p, topics::kControllerStatus, topics::kTelemetryProfile);
  dds_->status_msg.active_tasks().reserve(32);
  dds_->status_msg.active_contacts().reserve(8);
  dds_->batch = std::make_unique<dds::BatchWriter<msg::ControllerBatchPubSubType>>(
      p, topics::kControllerBatch);
  auto& batch = dds_->batch->batch();
  dds_->batch_commands = std::make_unique<dds::BatchSlots<msg::JointCommand>>(
      batch.commands(), topics::kTelemetryBatch, msg::JointCommand{});
  dds_->batch_tanks = std::make_unique<dds::BatchSlots<msg::TankState>>(
      batch.tanks(), topics::kTelemetryBatch, msg::TankState{});
  dds_->batch_statuses = std::make_unique<dds::BatchSlots<msg::ControllerStatus>>(
      batch.statuses(), topics::kTelemetryBatch, dds_->status_msg);
  dds_->description = std::make_unique<dds::Reader<msg::RobotDescriptionPubSubType>>(
      p, topics::kRobotDescription, topics::kRobotDescription,
      [this](const msg::RobotDescription& d, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(dds_->description_mutex);
        dds_->description_msg = d;
        have_description_ = true;
      });
  dds_->references = std::make_unique<dds::Reader<msg::ReferencesPubSubType>>(
      p, topics::kReferences, topics::kReferences,
      [this](const msg::References& r, const eprosima::fastdds::dds::SampleInfo&) {
        onReferences(r);
      });

  // The description and a complete plan must be in before the controller is ready.
  const auto t_wait = Clock::now();
  const auto end = Clock::now() + std::chrono::duration<double>(options_.start_timeout_s);
  // when the description and the plan came and the planner's writer matched (10 ms resolution)
  double description_ms = 0.0, plan_ms = 0.0, matched_ms = 0.0;
  while (!(have_description_ && have_plan_)) {
    const double waited = std::chrono::duration<double, std::milli>(Clock::now() - t_wait).count();
    if (!have_description_) description_ms = waited;
    if (!have_plan_) plan_ms = waited;
    if (dds_->references->matched() < 1) matched_ms = waited;
    if (dds::ShutdownSignal::requested())
      throw std::runtime_error(std::string("stopped while starting, waiting for ") +
                               (have_description_ ? "" : "robot_description ") +
                               (have_plan_ ? "" : "a references plan"));
    if (Clock::now() > end)
      throw std::runtime_error(std::string("no ") +
                               (have_description_ ? "" : "robot_description ") +
                               (have_plan_ ? "" : "references plan ") + "within " +
                               std::to_string(options_.start_timeout_s) + " s");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  control::RobotDescription robot;
  {
    std::lock_guard<std::mutex> lock(dds_->description_mutex);
    const auto& d = dds_->description_msg;
    robot.urdf = d.urdf();
    for (const auto& n : d.joint_names()) robot.joint_names.push_back(n.to_string());
    for (size_t k = 0; k < d.wrench_names().size(); ++k)
      robot.force_torque.push_back(
          {d.wrench_names()[k].to_string(),
           k < d.wrench_frames().size() ? d.wrench_frames()[k].to_string() : std::string()});
    plant_dt_ = d.time_step();
    if (!std::isfinite(plant_dt_) || plant_dt_ <= 0.0)
      throw std::runtime_error("robot_description: time_step " + std::to_string(plant_dt_) +
                               " s is not a step (> 0)");
    robot.initial_q = Eigen::Map<const Eigen::VectorXd>(
        d.initial_q().data(), static_cast<Eigen::Index>(d.initial_q().size()));
  }
  const auto t_build = Clock::now();
  control::ControlCycle::Settings settings;
  settings.wrist_sensor = options_.wrist_sensor;
  settings.ramps.time_s = options_.gain_ramp_s;
  auto cycle = std::make_unique<control::ControlCycle>(scenario_, robot, settings);
  {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    if (first_plan_) cycle->receive(std::move(*first_plan_));
    first_plan_.reset();
    cycle->build(robot.initial_q);
    cycle_ = std::move(cycle);
  }
  port_ = std::make_unique<Port>(*dds_, cycle_->model().nj, cycle_->estimator() == nullptr);
  std::cout << "passid-controller: robot_description in " << description_ms << " ms, plan "
            << plan_id_.load() << " in " << plan_ms << " ms (planner matched in " << matched_ms
            << " ms), built in "
            << std::chrono::duration<double, std::milli>(Clock::now() - t_build).count() << " ms"
            << (cycle_->tankBudget() ? " (tank from the plan)" : "") << std::endl;
  parameters_ = std::make_unique<dds::ParameterServer>(p, "controller");
  declareControllerParameters(*this, *parameters_);
  parameters_->start();
}

void ControllerComponent::onReferences(const msg::References& part) {
  if (!dds_->assembler.add(part)) return;
  if (have_plan_ && dds_->assembler.planId() == plan_id_) return;  // the same plan sent again
  wbc::Plan plan;
  plan.id = dds_->assembler.planId();
  for (const auto& m : dds_->assembler.plan()) {
    const std::string error = wbc_messages::appendMessage(m, plan.timeline);
    if (!error.empty()) {
      dds_->events->publish(last_t_, "plan_rejected", error);
      return;
    }
  }
  plan.tank = wbc_messages::tankBudget(dds_->assembler.plan());
  std::lock_guard<std::mutex> lock(plan_mutex_);
  if (cycle_)
    cycle_->receive(std::move(plan));  // adopted between two cycles
  else
    first_plan_ = std::make_unique<wbc::Plan>(std::move(plan));
  plan_id_ = dds_->assembler.planId();
  have_plan_ = true;
}

void ControllerComponent::activate() {
  auto& p = *dds_->participant;
  active_ = true;
  parameters_->setActive(true);
  dds_->state = std::make_unique<dds::Reader<msg::RobotStatePubSubType>>(
      p, topics::kRobotState, topics::kRobotState,
      [this](const msg::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) { onState(s); },
      /*newest_only=*/true);
  // ready once the state reader and the command writer see the sim
  const auto end = Clock::now() + std::chrono::duration<double>(options_.start_timeout_s);
  while (dds_->state->matched() < 1 || dds_->command->matched() < 1) {
    if (dds::ShutdownSignal::requested()) return;
    if (Clock::now() > end)
      throw std::runtime_error("the sim's robot_state/joint_command did not match");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ready_ = std::make_unique<dds::ReadyAnnouncer>(p, "controller");
  ready_->track(*dds_->batch);  // the recorder reads the batches, not the 1 kHz topics
}

void ControllerComponent::deactivate() {
  active_ = false;
  if (dds_) {
    dds_->state.reset();     // no callback after this
    dds_->flushBatch(true);  // the cycles since the last batch; the stream ends cleanly
    dds_->batch->waitForAcknowledgments(std::chrono::milliseconds(500));
  }
  if (parameters_) parameters_->setActive(false);
}

void ControllerComponent::shutdown() {
  std::cout << "passid-controller: " << cycles_.load() << " cycles\n";
  releaseEndpoints();
}

bool ControllerComponent::spinOnce() {
  if (ready_) ready_->tick();
  return true;
}

void ControllerComponent::onState(const msg::RobotState& state) {
  if (!active_) return;
  const auto t0 = Clock::now();
  if (last_seq_ >= 0 && state.seq() <= static_cast<std::uint64_t>(last_seq_)) {
    // stale, or re-sent by the lockstep sim because our command was lost (best-effort 1 kHz
    // topics): each state is computed once; the same command is sent again for a re-sent one
    const std::uint64_t behind = static_cast<std::uint64_t>(last_seq_) - state.seq();
    if (behind == 0)
      dds_->command->write(dds_->command_msg);
    else if (static_cast<double>(behind) * plant_dt_ > kPlausibleLead)  // not a reordering
      rejected_.add(*dds_->events, last_t_,
                    "seq " + std::to_string(state.seq()) + " is " + std::to_string(behind) +
                        " behind the stream's " + std::to_string(last_seq_) +
                        " (a restarted plant is not followed: restart the controller)");
    return;
  }
  if (const std::string problem = implausibleState(state.seq(), state.t(), t0); !problem.empty()) {
    rejected_.add(*dds_->events, last_t_,
                  problem);  // not adopted: the real stream goes on being followed
    return;
  }
  const long seq = static_cast<long>(state.seq());
  last_seq_ = seq;
  adopted_t_ = state.t();
  adopted_at_ = t0;
  parameters_->applyPending(state.t());  // runtime parameters, between two cycles
  port_->state = &state;
  const wbc::ControllerOutput& out = cycle_->cycle(*port_);  // the one control cycle
  if (cycle_->state().valid) last_t_ = state.t();
  if (out.tank.first_cycle) first_seq_ = state.seq();  // a new controller's storage_initial
  cycles_.fetch_add(1);
  const double total_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  publish(state, out);
  dds_->status_msg.total_us(total_us);
  dds_->status->write(dds_->status_msg);
  // the run's last state (the sim steps no further) ends a batch, so nothing waits for a stop
  dds_->batchCycle(state.t() >= scenario_.duration - 0.5 * plant_dt_);
  if (cycle_->hasEvents())
    for (const auto& e : cycle_->takeEvents()) dds_->events->publish(e.t, e.kind, e.detail);
}

std::string ControllerComponent::implausibleState(std::uint64_t seq, double t,
                                                  Clock::time_point now) const {
  // judged on numbers only; the text is made when a state is refused (the accepted path, every
  // cycle, allocates nothing)
  const double dt = plant_dt_;
  auto refuse = [&](const auto&... why) {
    std::ostringstream o;
    o.precision(10);
    o << "seq " << seq << " t=" << t << " s: ";
    (o << ... << why);
    return o.str();
  };
  // the plant's clock: t = seq dt (seq 0 at t 0), up to rounding
  const double tolerance = 0.5 * dt + 1e-9 * std::abs(t);
  if (!std::isfinite(t)) return refuse("t is not finite");
  if (seq > static_cast<std::uint64_t>(std::numeric_limits<long>::max() / 2))
    return refuse("seq out of range");
  if (last_seq_ < 0) {
    // the first state has no history: it must be on the plant's clock and within the run
    const double expected = static_cast<double>(seq) * dt;
    if (std::abs(t - expected) > tolerance)
      return refuse("the first state's t is not seq x the plant's step ", dt, " s (", expected,
                    " s)");
    if (t > scenario_.duration + kPlausibleLead)
      return refuse("the first state is beyond the run's duration ", scenario_.duration, " s");
    return {};
  }
  const double jump = static_cast<double>(seq - static_cast<std::uint64_t>(last_seq_));
  // the plant steps in real time at most (lockstep: only on our commands): a jump beyond what
  // it can have stepped since the last state (twice the wall time, plus a second) is not it
  const double elapsed = std::chrono::duration<double>(now - adopted_at_).count();
  if (jump * dt > kPlausibleLead + 2.0 * elapsed)
    return refuse(static_cast<long long>(jump), " steps ahead of seq ", last_seq_, " after ",
                  elapsed, " s: more than the plant can have stepped");
  const double expected = adopted_t_ + jump * dt;
  if (std::abs(t - expected) > tolerance)
    return refuse("t does not follow seq ", last_seq_, " t=", adopted_t_, " s at the plant's step ",
                  dt, " s (", expected, " s)");
  return {};
}

void ControllerComponent::publish(const msg::RobotState& state, const wbc::ControllerOutput& out) {
  const wbc::Controller& controller = cycle_->controller();
  auto& k = dds_->tank_msg;
  const auto& tk = out.tank;
  k.seq(state.seq());
  k.t(out.t);
  k.mode(controller.settings().mode == wbc::ControllerMode::Passive ? 0 : 1);
  k.energy(tk.energy), k.energy_rate(tk.energy_rate), k.alpha(tk.alpha), k.beta(tk.beta);
  k.gamma(tk.gamma), k.b_sigma(tk.b_sigma), k.b_phi(tk.b_phi), k.s(tk.s), k.s_dot(tk.s_dot);
  k.h(tk.h), k.h_dot(tk.h_dot), k.port_power(tk.port_power), k.h_ext(tk.h_ext);
  k.storage_correction(tk.storage_correction), k.port_correction(tk.port_correction);
  k.storage_initial(tk.storage_initial), k.first_seq(first_seq_), k.s_paper(tk.s_paper);
  const auto& tank_now = cycle_->controller().tank().parameters();
  k.lambda_kp_min_eig(tk.lambda_kp_min_eig), k.e_min(tank_now.e_min), k.e_max(tank_now.e_max);
  k.p_low(tk.p_low);  // eq. 28's threshold this cycle (tank.power_limit)
  dds_->tank->write(k);

  control::CycleTelemetry& tm = telemetry_;
  cycle_->telemetry(tm);
  auto& s = dds_->status_msg;
  s.seq(state.seq());
  s.t(out.t);
  s.step_status(static_cast<uint8_t>(out.status));
  s.qp_status(static_cast<uint8_t>(out.qp_status));
  s.qp_iterations(static_cast<uint16_t>(out.qp_iterations));
  s.dynamics_us(out.timings.dynamics_us), s.tank_us(out.timings.tank_us);
  s.build_us(out.timings.build_us), s.solve_us(out.timings.solve_us);
  s.fallback_used(out.status != wbc::StepStatus::Ok);
  s.contact_residual(out.contact_residual);
  s.plan_time(tm.plan_time);
  s.plan_rate(tm.plan_rate);
  s.contact_lost(tm.contact_lost);
  s.force_task_active(tm.force_task_active);
  s.force_desired(tm.force_desired);
  s.force_measured(tm.force_measured);
  s.com().x(tm.com.x()), s.com().y(tm.com.y()), s.com().z(tm.com.z());
  if (tm.com_reference.allFinite()) {
    const auto& r = tm.com_reference;
    s.com_reference().x(r.x()), s.com_reference().y(r.y()), s.com_reference().z(r.z());
  }
  // the soles and their references (walk: the plan's sole trajectories; else the contacts' hold)
  msg::Vector3* out_position[2] = {&s.left_sole(), &s.right_sole()};
  msg::Vector3* out_reference[2] = {&s.left_sole_reference(), &s.right_sole_reference()};
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector3d &p = tm.sole[j], &r = tm.sole_reference[j];
    out_position[j]->x(p.x()), out_position[j]->y(p.y()), out_position[j]->z(p.z());
    out_reference[j]->x(r.x()), out_reference[j]->y(r.y()), out_reference[j]->z(r.z());
  }
  s.base_estimated(tm.base_estimated);
  wbc_messages::setBase(tm.base_q, tm.base_v, s.base_position(), s.base_orientation(),
                        s.base_linear_velocity(), s.base_angular_velocity());
  s.estimator_us(tm.estimator_us);
  s.active_tasks().clear();
  for (const auto& n : cycle_->taskNames())
    if (controller.taskActive(n)) s.active_tasks().push_back(n);
  s.active_contacts().clear();
  for (const wbc::Contact* c : cycle_->contacts())
    if (c->inQp()) s.active_contacts().push_back(c->name());
}

}  // namespace passid::controller
