// ControllerComponent: the control cycle on the state's DDS thread, plans adopted between cycles.
#include "passid/controller/controller_component.hpp"

#include <array>
#include <chrono>
#include <iostream>
#include <limits>
#include <thread>

#include "passid/controller/controller_parameters.hpp"
#include "passid/dds/event_writer.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/planner_bridge/run_inprocess.hpp"
#include "passid/planner_bridge/scenario_controller.hpp"
#include "passid/wbc/controller_config.hpp"
#include "passid/wbc_messages/reference_messages.hpp"
#include "passid/wbc_messages/state_messages.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ReferencesPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace passid::controller {

namespace topics = dds::topics;
using Clock = std::chrono::steady_clock;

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
    : Component("controller"), options_(std::move(options)) {
  ramps_.settings.time_s = options_.gain_ramp_s;
}

ControllerComponent::~ControllerComponent() {
  // endpoints that live on the participant go first
  ready_.reset();
  parameters_.reset();
  dds_.reset();
}

void ControllerComponent::configure() {
  scenario_ = planner_bridge::loadScenario(options_.common.config, options_.overrides);
  const auto plant_config = planner_bridge::scenarioPlantConfig(scenario_);
  model_ = std::make_unique<dynamics::Model>(dynamics::buildModelFromUrdfFile(plant_config.urdf));
  for (const auto& ft : plant_config.force_torque)
    if (ft.name == options_.wrist_sensor) wrist_frame_ = ft.frame;
  if (wrist_frame_.empty())
    throw std::runtime_error(scenario_.file + ": the plant has no F/T sensor '" +
                             options_.wrist_sensor + "'");
  q_ = Eigen::VectorXd::Zero(model_->nq);
  v_ = Eigen::VectorXd::Zero(model_->nv);
  // names for the status message, from the merged controller configuration
  for (const auto& t : scenario_.controller["tasks"])
    task_names_.push_back(t["name"].as<std::string>());
  for (const auto& c : scenario_.controller["contacts"])
    contact_names_.push_back(c["name"].as<std::string>());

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
  {
    std::lock_guard<std::mutex> lock(dds_->description_mutex);
    const auto& d = dds_->description_msg;
    if (static_cast<int>(d.joint_names().size()) != model_->nj)
      throw std::runtime_error("robot_description has " + std::to_string(d.joint_names().size()) +
                               " joints, the model " + std::to_string(model_->nj));
    for (int i = 0; i < model_->nj; ++i)
      if (d.joint_names()[static_cast<size_t>(i)].to_string() !=
          model_->joint_names[static_cast<size_t>(i)])
        throw std::runtime_error("robot_description joint " + std::to_string(i) + " is '" +
                                 d.joint_names()[static_cast<size_t>(i)].to_string() +
                                 "', the model's '" + model_->joint_names[static_cast<size_t>(i)] +
                                 "'");
    for (size_t k = 0; k < d.wrench_names().size(); ++k)
      if (d.wrench_names()[k].to_string() == options_.wrist_sensor)
        wrist_index_ = static_cast<int>(k);
    if (wrist_index_ < 0)
      throw std::runtime_error("robot_description has no F/T sensor '" + options_.wrist_sensor +
                               "'");
    if (static_cast<int>(d.initial_q().size()) != model_->nq)
      throw std::runtime_error("robot_description has no initial configuration of size nq");
    Eigen::VectorXd q0(model_->nq);
    for (int i = 0; i < model_->nq; ++i) q0[i] = d.initial_q()[static_cast<size_t>(i)];
    q_initial_ = q0;
    const auto t_build = Clock::now();
    build(q0);
    std::cout << "passid-controller: robot_description in " << description_ms << " ms, plan "
              << plan_id_ << " in " << plan_ms << " ms (planner matched in " << matched_ms
              << " ms), built in "
              << std::chrono::duration<double, std::milli>(Clock::now() - t_build).count() << " ms"
              << std::endl;
  }
  parameters_ = std::make_unique<dds::ParameterServer>(p, "controller");
  declareControllerParameters(*this, *parameters_);
  parameters_->start();
}

void ControllerComponent::build(const Eigen::VectorXd& q0) {
  // Both built before either replaces the current pair: a failure (e.g. the scenario's hand
  // goal out of reach from a fallen robot) leaves the running controller as it was.
  planner_bridge::ScenarioController built =
      planner_bridge::buildScenarioController(scenario_, *model_, q0, wrist_frame_);
  supervisor_.reset();
  controller_ = std::move(built.controller);
  supervisor_ = std::move(built.supervisor);
  // resolved once per build: the status message is filled every cycle
  com_task_ = dynamic_cast<const wbc::ComTask*>(controller_->task("com"));
  contacts_.clear();
  for (const auto& n : contact_names_)
    if (const wbc::Contact* c = controller_->contact(n); c != nullptr) contacts_.push_back(c);
  soles_.emplace(*controller_, supervisor_->info());
  ramps_.configure(*controller_, task_names_);  // a rebuilt controller drops running ramps
  adopted_ = false;
  stepped_ = false;
  adoptPlan();  // the planner's plan replaces the scenario's own script
}

void ControllerComponent::onReferences(const msg::References& part) {
  if (!dds_->assembler.add(part)) return;
  if (have_plan_ && dds_->assembler.planId() == plan_id_) return;  // the same plan sent again
  auto timeline = std::make_unique<wbc::ReferenceTimeline>();
  for (const auto& m : dds_->assembler.plan()) {
    const std::string error = wbc_messages::appendMessage(m, *timeline);
    if (!error.empty()) {
      dds_->events->publish(last_t_, "plan_rejected", error);
      return;
    }
  }
  std::lock_guard<std::mutex> lock(plan_mutex_);
  pending_plan_ = std::move(timeline);
  plan_id_ = dds_->assembler.planId();
  have_plan_ = true;
}

void ControllerComponent::adoptPlan() {
  std::unique_lock<std::mutex> lock(plan_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !supervisor_) return;
  if (!pending_plan_ && (adopted_ || !current_plan_)) return;
  if (!pending_plan_) pending_plan_ = std::make_unique<wbc::ReferenceTimeline>(*current_plan_);
  adopted_ = true;
  auto& timeline = supervisor_->timeline();
  timeline.clear();
  for (const auto& s : pending_plan_->segments()) timeline.add(s);
  for (const auto& e : pending_plan_->events()) timeline.add(e);
  current_plan_ = std::move(pending_plan_);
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
}

void ControllerComponent::deactivate() {
  active_ = false;
  if (dds_) dds_->state.reset();  // no callback after this
  if (parameters_) parameters_->setActive(false);
}

void ControllerComponent::shutdown() {
  std::cout << "passid-controller: " << cycles_.load() << " cycles\n";
  ready_.reset();
  parameters_.reset();
  dds_.reset();
}

bool ControllerComponent::spinOnce() {
  if (ready_) ready_->tick();
  return true;
}

void ControllerComponent::onState(const msg::RobotState& state) {
  if (!active_) return;
  const auto t0 = Clock::now();
  const long seq = static_cast<long>(state.seq());
  if (seq <= last_seq_) {
    // stale, or re-sent by the lockstep sim because our command was lost (best-effort 1 kHz
    // topics): each state is computed once; the same command is sent again for a re-sent one
    if (seq == last_seq_) dds_->command->write(dds_->command_msg);
    return;
  }
  last_seq_ = seq;
  const double t = state.t();
  parameters_->applyPending(t);
  adoptPlan();
  const std::string bad = wbc_messages::stateToVectors(state, model_->nj, q_, v_);
  if (bad.empty() && cycles_.load() == 0 && (q_ - q_initial_).norm() > 1e-3) {
    // started (or restarted) in mid-run: the contacts and references start from this state
    try {
      const auto t_build = Clock::now();
      build(q_);
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t_build).count();
      dds_->events->publish(t, "rebuilt",
                            "the first state is not the plant's initial configuration (built in " +
                                std::to_string(static_cast<int>(ms)) + " ms)");
    } catch (const std::exception& e) {
      // no exception may leave the DDS thread: keep the controller built at the initial state
      dds_->events->publish(t, "rebuild_failed", e.what());
    }
  }
  if (!bad.empty() || t < last_t_) {
    // hold the last good torque (the controller's BadState path) and say so
    q_.setConstant(std::numeric_limits<double>::quiet_NaN());
  } else {
    last_t_ = t;
    ramps_.advance(t);  // gain ramps: this cycle's gains, before the step
    supervisor_->update(t, q_, v_, wbc_messages::wrench(state, wrist_index_));
  }
  const wbc::ControllerOutput& out = controller_->step(t, q_, v_);
  if (!stepped_ && out.status != wbc::StepStatus::BadState) {
    stepped_ = true;  // this controller's first cycle: its storage_initial belongs to it
    first_seq_ = state.seq();
  }
  auto& c = dds_->command_msg;
  c.seq(state.seq());
  c.t(t);
  c.nj(static_cast<uint16_t>(model_->nj));
  for (int i = 0; i < model_->nj; ++i) c.tau()[static_cast<size_t>(i)] = out.tau[i];
  c.status(static_cast<uint8_t>(out.status));
  dds_->command->write(c);
  cycles_.fetch_add(1);
  const double total_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  publish(state, out);
  dds_->status_msg.total_us(total_us);
  dds_->status->write(dds_->status_msg);
  if (ramps_.anyFinished())
    for (const auto& line : ramps_.takeFinished()) dds_->events->publish(t, "gain_ramp_done", line);
  if (supervisor_->detector().lost() && !loss_reported_) {
    loss_reported_ = true;
    dds_->events->publish(t, "contact_lost", supervisor_->detector().reason());
  }
}

void ControllerComponent::publish(const msg::RobotState& state, const wbc::ControllerOutput& out) {
  auto& k = dds_->tank_msg;
  const auto& tk = out.tank;
  k.seq(state.seq());
  k.t(out.t);
  k.mode(controller_->settings().mode == wbc::ControllerMode::Passive ? 0 : 1);
  k.energy(tk.energy), k.energy_rate(tk.energy_rate), k.alpha(tk.alpha), k.beta(tk.beta);
  k.gamma(tk.gamma), k.b_sigma(tk.b_sigma), k.b_phi(tk.b_phi), k.s(tk.s), k.s_dot(tk.s_dot);
  k.h(tk.h), k.h_dot(tk.h_dot), k.port_power(tk.port_power), k.h_ext(tk.h_ext);
  k.storage_correction(tk.storage_correction), k.port_correction(tk.port_correction);
  k.storage_initial(tk.storage_initial), k.first_seq(first_seq_), k.s_paper(tk.s_paper);
  const auto& tank_now = controller_->tank().parameters();
  k.lambda_kp_min_eig(tk.lambda_kp_min_eig), k.e_min(tank_now.e_min), k.e_max(tank_now.e_max);
  k.p_low(tank_now.p_low);
  dds_->tank->write(k);

  auto& s = dds_->status_msg;
  s.seq(state.seq());
  s.t(out.t);
  s.step_status(static_cast<uint8_t>(out.status));
  s.qp_status(static_cast<uint8_t>(out.qp_status));
  s.qp_iterations(static_cast<uint16_t>(out.qp_iterations));
  s.dynamics_us(out.timings.dynamics_us), s.tank_us(out.timings.tank_us);
  s.build_us(out.timings.build_us), s.solve_us(out.timings.solve_us);
  s.fallback_used(out.status != wbc::StepStatus::Ok);
  s.contact_lost(supervisor_->detector().lost());
  s.force_task_active(controller_->forceTaskActive(supervisor_->info().force_task));
  s.force_desired(supervisor_->desiredNormalForce());
  s.force_measured(supervisor_->contactWrench()[2]);
  const auto& com = controller_->data().com;
  s.com().x(com.x()), s.com().y(com.y()), s.com().z(com.z());
  if (com_task_ != nullptr) {
    const auto& r = com_task_->referencePosition();
    s.com_reference().x(r.x()), s.com_reference().y(r.y()), s.com_reference().z(r.z());
  }
  // the soles and their references (walk: the plan's sole trajectories; else the contacts' hold)
  std::array<Eigen::Vector3d, 2> position, reference;
  soles_->read(*controller_, position, reference);
  msg::Vector3* out_position[2] = {&s.left_sole(), &s.right_sole()};
  msg::Vector3* out_reference[2] = {&s.left_sole_reference(), &s.right_sole_reference()};
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d &p = position[k], &r = reference[k];
    out_position[k]->x(p.x()), out_position[k]->y(p.y()), out_position[k]->z(p.z());
    out_reference[k]->x(r.x()), out_reference[k]->y(r.y()), out_reference[k]->z(r.z());
  }
  s.active_tasks().clear();
  for (const auto& n : task_names_)
    if (controller_->taskActive(n)) s.active_tasks().push_back(n);
  s.active_contacts().clear();
  for (const wbc::Contact* c : contacts_)
    if (c->inQp()) s.active_contacts().push_back(c->name());
}

}  // namespace passid::controller
