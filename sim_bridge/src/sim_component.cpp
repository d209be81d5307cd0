// SimComponent: plant stepping loops and their DDS endpoints.
#include "passid/sim_bridge/sim_component.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "passid/dds/batch_slots.hpp"
#include "passid/dds/batch_writer.hpp"
#include "passid/dds/event_writer.hpp"
#include "passid/dds/parameter_server.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/run_analysis/quantile.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"
#include "passid/wbc_messages/state_messages.hpp"
#include "passid_msgs/BatchesPubSubTypes.h"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"

namespace passid::sim_bridge {

namespace topics = dds::topics;

struct SimComponent::Dds {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Writer<msg::RobotDescriptionPubSubType>> description;
  std::unique_ptr<dds::Writer<msg::RobotStatePubSubType>> state;
  std::unique_ptr<dds::EventWriter> events;
  std::unique_ptr<dds::Reader<msg::JointCommandPubSubType>> commands;
  std::unique_ptr<dds::Reader<msg::EventPubSubType>> event_reader;
  std::unique_ptr<dds::ParameterServer> params;  // armed, arm_ramp_s
  msg::RobotState state_msg;
  std::vector<int> ft_index;
  // robot_state_batch: the new states, topics::kTelemetryBatch at a time (idl/Batches.idl)
  std::unique_ptr<dds::BatchWriter<msg::RobotStateBatchPubSubType>> batch;
  std::unique_ptr<dds::BatchSlots<msg::RobotState>> batch_slots;
  long last_batched_seq = -1;

  /// A published state into the batch (a re-sent one is there already); written when full.
  void batchState(const msg::RobotState& s) {
    if (static_cast<long>(s.seq()) <= last_batched_seq) return;
    last_batched_seq = static_cast<long>(s.seq());
    batch_slots->append(s);
    if (batch_slots->size() >= static_cast<std::size_t>(topics::kTelemetryBatch)) flushBatch();
  }
  /// Writes the states batched since the last batch, if any; `last`: also when none, the
  /// stream's clean end.
  void flushBatch(bool last = false) {
    if (batch->send(batch_slots->size(), last)) batch_slots->clear();
  }
};

void addSimOptions(CLI::App& app, SimOptions& o) {
  dds::addComponentOptions(app, o.common);
  app.add_option("--set", o.overrides, "scenario override key=value (repeatable)");
  app.add_option("--mode", o.mode, "lockstep | realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("--wait-for", o.wait_for, "components whose ready event starts the loop")
      ->delimiter(',');
  app.add_option("--duration", o.duration, "s of sim time (default: the scenario's)");
  app.add_option("--deadline-ms", o.deadline_ms, "real time: command deadline [ms]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--damping", o.damping, "N.m.s/rad of the damping fallback")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--start-timeout", o.start_timeout_s, "s to wait for the ready events")
      ->capture_default_str();
  app.add_flag("--start-armed", o.start_armed,
               "real time: apply the controller's torque from the start (else hold the posture "
               "until armed: passid arm); lockstep runs are always armed");
}

SimComponent::SimComponent(SimOptions options) : Component("sim"), options_(std::move(options)) {}

SimComponent::~SimComponent() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  shutdown();  // the readers first (a component destroyed without its stop)
}

void SimComponent::configure() {
  const auto scenario = scenario::loadScenario(options_.common.config, options_.overrides);
  duration_ = options_.duration >= 0.0 ? options_.duration : scenario.duration;
  plant_ = std::make_unique<Plant>(scenarioPlantConfig(scenario));
  const int nj = plant_->model().nj;
  command_tau_ = Eigen::VectorXd::Zero(nj);
  tau_ = Eigen::VectorXd::Zero(nj);
  hold_tau_ = Eigen::VectorXd::Zero(nj);
  hold_q_ = plant_->q().segment(7, nj);
  arm_ = ArmBlend(options_.mode == "lockstep" || options_.start_armed, options_.arm_ramp_s);
  for (const auto& box : plant_->config().boxes)
    bodies_present_.emplace_back(box.name, plant_->hasBody(box.name));

  dds_ = std::make_unique<Dds>();
  auto o = options_.common.dds;
  o.name = "sim";
  dds_->participant = std::make_unique<dds::Participant>(o);
  auto& p = *dds_->participant;
  dds_->events = std::make_unique<dds::EventWriter>(p, "sim");
  declareParameters(p);
  dds_->description = std::make_unique<dds::Writer<msg::RobotDescriptionPubSubType>>(
      p, topics::kRobotDescription, topics::kRobotDescription);
  dds_->state = std::make_unique<dds::Writer<msg::RobotStatePubSubType>>(p, topics::kRobotState,
                                                                         topics::kRobotState);
  dds_->batch = std::make_unique<dds::BatchWriter<msg::RobotStateBatchPubSubType>>(
      p, topics::kRobotStateBatch);
  dds_->batch_slots = std::make_unique<dds::BatchSlots<msg::RobotState>>(
      dds_->batch->batch().states(), topics::kTelemetryBatch, msg::RobotState{});
  dds_->commands = std::make_unique<dds::Reader<msg::JointCommandPubSubType>>(
      p, topics::kJointCommand, topics::kJointCommand,
      [this](const msg::JointCommand& c, const eprosima::fastdds::dds::SampleInfo&) {
        onCommand(static_cast<long>(c.seq()), c.tau().data(), c.nj());
      });
  dds_->event_reader = std::make_unique<dds::Reader<msg::EventPubSubType>>(
      p, topics::kEvents, topics::kEvents,
      [this](const msg::Event& e, const eprosima::fastdds::dds::SampleInfo& info) {
        const std::string kind = e.kind().to_string();
        if (kind != "ready" && kind != "recorder_matched") return;
        std::lock_guard<std::mutex> lock(command_mutex_);
        (kind == "ready" ? ready_ : recorder_matched_).insert(e.source().to_string());
        if (const auto recorder = dds::recorderOf(e, info)) recorder_ = recorder;
        command_cv_.notify_all();
      });

  // the description: URDF text, joint order, F/T sensors
  msg::RobotDescription d;
  d.robot_name(plant_->model().name.substr(0, 63));
  {
    std::ifstream urdf(plant_->config().urdf);
    std::stringstream text;
    text << urdf.rdbuf();
    d.urdf(text.str());
  }
  for (const auto& n : plant_->model().joint_names) d.joint_names().push_back(n);
  for (const auto& ft : plant_->config().force_torque) {
    d.wrench_names().push_back(ft.name);
    d.wrench_frames().push_back(ft.frame);
    dds_->ft_index.push_back(plant_->forceTorqueIndex(ft.name));
  }
  d.time_step(plant_->timeStep());
  d.lockstep(options_.mode == "lockstep");
  for (int i = 0; i < plant_->q().size(); ++i) d.initial_q().push_back(plant_->q()[i]);
  dds_->description->write(d);
}

void SimComponent::declareParameters(dds::Participant& p) {
  dds_->params = std::make_unique<dds::ParameterServer>(p, "sim");
  dds::ParameterSpec armed;
  armed.name = "armed";
  armed.min_value = 0.0;
  armed.max_value = 1.0;
  armed.doc = "1 arms the torque source (the controller's torque blended in), 0 disarms";
  dds_->params->declare(
      armed,
      [this](const std::vector<double>& v, const std::string&, std::string& detail) {
        if (options_.mode == "lockstep") return std::string("a lockstep run is armed from start");
        if (v[0] != 0.0 && v[0] != 1.0) return std::string("armed takes 0 or 1");
        const bool arm = v[0] == 1.0;
        std::ostringstream text;
        text << "by " << dds_->params->requester() << ", over " << arm_.ramp() << " s"
             << (arm ? " from the posture hold" : " back to a posture hold");
        detail = text.str();
        if (arm != arm_.target()) {
          // a disarm holds the posture it starts from (once fully disarmed, nothing moves it)
          if (!arm && arm_.weight() == 1.0) hold_q_ = plant_->q().segment(7, plant_->model().nj);
          arm_.request(arm);
          dds_->events->publish(plant_->time(), arm ? "armed" : "disarmed", detail, arm_.ramp());
        }
        return std::string();
      },
      [this] { return std::vector<double>{arm_.target() ? 1.0 : 0.0}; });
  dds::ParameterSpec ramp;
  ramp.name = "arm_ramp_s";
  ramp.min_value = 0.0;
  ramp.max_value = 10.0;
  ramp.unit = "s";
  ramp.doc = "time over which arming (disarming) blends the controller's torque in (out)";
  dds_->params->declare(
      ramp,
      [this](const std::vector<double>& v, const std::string&, std::string&) {
        arm_.setRamp(v[0]);
        return std::string();
      },
      [this] { return std::vector<double>{arm_.ramp()}; });
  dds_->params->start();
}

void SimComponent::activate() {
  dds_->params->setActive(true);
  stop_ = false;
  thread_ = std::thread([this] { loop(); });
}

void SimComponent::deactivate() {
  stop_ = true;
  command_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimComponent::shutdown() {
  // readers first, while the writers they use are intact: no callback runs past this point (a
  // command arriving during the stop once found dds_ already null inside its reset: SIGSEGV)
  if (dds_) {
    dds_->commands.reset();
    dds_->event_reader.reset();
    dds_->params.reset();
  }
  dds_.reset();
}

std::string SimComponent::commandProblem(long seq, const double* tau, int nj) const {
  // judged on numbers; the text is made only for a refused command (a valid one, every cycle,
  // allocates nothing)
  const dynamics::Model& model = plant_->model();
  if (nj != model.nj) {
    std::ostringstream o;
    o << "seq " << seq << ": " << nj << " joints, the robot has " << model.nj;
    return o.str();
  }
  for (int i = 0; i < nj; ++i) {
    const double limit = model.effort_limit[i];
    // the controller saturates its torques at these limits itself: beyond them (past rounding)
    // is a peer that does not know this robot
    if (std::isfinite(tau[i]) && std::abs(tau[i]) <= limit * (1.0 + 1e-9) + 1e-9) continue;
    std::ostringstream o;
    o.precision(6);
    o << "seq " << seq << ": joint " << i << " (" << model.joint_names[static_cast<size_t>(i)]
      << ") tau=" << tau[i];
    if (std::isfinite(tau[i])) o << " N.m beyond its effort limit " << limit << " N.m";
    return o.str();
  }
  return {};
}

void SimComponent::onCommand(long seq, const double* tau, int nj) {
  // validated where it is received: a bad command is never applied nor repaired; it counts as
  // no command (real time: the damping fallback after the deadline; lockstep: the state waits)
  if (const std::string problem = commandProblem(seq, tau, nj); !problem.empty()) {
    rejected_.add(*dds_->events, plant_time_.load(), problem);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(command_mutex_);
    for (int i = 0; i < nj; ++i) command_tau_[i] = tau[i];
    command_seq_ = seq;
    command_time_ = Clock::now();
    // real time: the latency of a command that answers one of the last states published
    if (!lockstep_running_ && seq >= 0 && seq <= realtime_published_ &&
        realtime_published_ - seq < kPublishRing && wait_us_.size() < wait_us_.capacity())
      wait_us_.push_back(std::chrono::duration<double, std::micro>(
                             command_time_ - publish_time_[static_cast<size_t>(seq % kPublishRing)])
                             .count());
    command_cv_.notify_all();
  }
  if (lockstep_running_ && !lockstep_done_) lockstepStep();
}

void SimComponent::lockstepStep() {
  // a command delivered inside this thread's own state write (intra-process delivery, as in
  // passid-container): the step that wrote the state takes it once the write returns
  if (publishing_thread_.load() == std::this_thread::get_id()) return;
  std::lock_guard<std::mutex> step_lock(step_mutex_);
  stepWhileCommanded();
}

void SimComponent::stepWhileCommanded(long publish_first) {
  publishing_thread_ = std::this_thread::get_id();
  if (publish_first >= 0) publishState(publish_first);
  while (stepOnce()) {
  }
  publishing_thread_ = std::thread::id();
}

bool SimComponent::stepOnce() {
  if (!lockstep_running_ || lockstep_done_ || stop_) return false;
  dds_->params->applyPending(plant_->time());  // between two steps (armed is refused here)
  {
    std::lock_guard<std::mutex> lock(command_mutex_);
    if (command_seq_ != lockstep_seq_) return false;  // not yet come, old or duplicate
    tau_ = command_tau_;
  }
  if (wait_us_.size() < wait_us_.capacity())
    wait_us_.push_back(
        std::chrono::duration<double, std::micro>(Clock::now() - published_at_).count());
  const auto t0 = Clock::now();
  plant_->step(tau_);
  if (step_us_.size() < step_us_.capacity())
    step_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  afterStep();
  ++lockstep_seq_;
  published_at_ = Clock::now();
  publishState(lockstep_seq_);
  if (plant_->time() >= duration_ - 1e-9) {
    lockstep_done_ = true;
    std::lock_guard<std::mutex> lock(command_mutex_);
    command_cv_.notify_all();
    return false;
  }
  return true;  // its command may have come inside the write (intra-process): step again
}

void SimComponent::publishState(long seq) {
  auto& s = dds_->state_msg;
  s.seq(static_cast<uint64_t>(seq));
  s.t(plant_->time());
  const auto& r = plant_->sensors();
  wbc_messages::vectorsToState(plant_->q(), plant_->v(), s);
  const int nj = plant_->model().nj;
  for (int i = 0; i < nj; ++i) {
    s.q()[i] = r.joint_position[i];  // sensors (noise when configured); base: ground truth
    s.v()[i] = r.joint_velocity[i];
    s.tau()[i] = r.joint_torque[i];
  }
  s.n_wrenches(static_cast<uint16_t>(dds_->ft_index.size()));
  for (size_t k = 0; k < dds_->ft_index.size(); ++k)
    wbc_messages::setWrench(s.wrench()[k], r.force_torque[static_cast<size_t>(dds_->ft_index[k])]);
  s.imu_orientation().x(r.imu_orientation.x()), s.imu_orientation().y(r.imu_orientation.y());
  s.imu_orientation().z(r.imu_orientation.z()), s.imu_orientation().w(r.imu_orientation.w());
  s.imu_angular_velocity().x(r.imu_angular_velocity.x());
  s.imu_angular_velocity().y(r.imu_angular_velocity.y());
  s.imu_angular_velocity().z(r.imu_angular_velocity.z());
  s.imu_linear_acceleration().x(r.imu_linear_acceleration.x());
  s.imu_linear_acceleration().y(r.imu_linear_acceleration.y());
  s.imu_linear_acceleration().z(r.imu_linear_acceleration.z());
  s.flags(static_cast<uint8_t>((plant_->fallen() ? msg::STATE_FALLEN : 0) |
                               (damping_ ? msg::STATE_DAMPING : 0)));
  dds_->state->write(s);
  dds_->batchState(s);
}

void SimComponent::afterStep() {
  steps_.fetch_add(1);
  plant_time_ = plant_->time();
  if (plant_->fallen() && !fell_reported_) {
    fell_reported_ = true;
    dds_->events->publish(plant_->time(), "fell", plant_->fallEvent()->reason, plant_->time());
  }
  for (auto& [name, present] : bodies_present_) {
    const bool now = plant_->hasBody(name);
    if (now != present)
      dds_->events->publish(plant_->time(), now ? "body_added" : "body_removed", name,
                            plant_->time());
    present = now;
  }
}

bool SimComponent::waitForReady() {
  const auto end = Clock::now() + std::chrono::duration<double>(options_.start_timeout_s);
  const bool recorded = std::find(options_.wait_for.begin(), options_.wait_for.end(), "recorder") !=
                        options_.wait_for.end();
  std::unique_lock<std::mutex> lock(command_mutex_);
  while (!stop_) {
    // what is still missing: a ready event, or (with a recorder) a writer not yet sending to it
    std::string not_ready, not_matched;
    for (const auto& c : options_.wait_for) {
      if (ready_.count(c) == 0) not_ready += " " + c;
      if (recorded && c != "recorder" && recorder_matched_.count(c) == 0) not_matched += " " + c;
    }
    if (recorded && !(recorder_ && dds_->batch->matchedReaderOf(*recorder_))) not_matched += " sim";
    if (not_ready.empty() && not_matched.empty()) return true;
    if (Clock::now() > end) {
      lock.unlock();
      dds_->events->publish(
          plant_->time(), "start_timeout",
          (not_ready.empty() ? "" : "no ready event from:" + not_ready) +
              (not_ready.empty() || not_matched.empty() ? "" : "; ") +
              (not_matched.empty() ? ""
                                   : "writers not yet sending to the recorder:" + not_matched));
      return false;
    }
    command_cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
  return false;
}

void SimComponent::loop() {
  if (!waitForReady()) {
    dds::ShutdownSignal::request();
    return;
  }
  dds_->events->publish(plant_->time(), "started", options_.mode);
  if (options_.mode == "lockstep")
    runLockstep();
  else
    runRealtime();
  {
    std::lock_guard<std::mutex> step_lock(step_mutex_);  // no step in flight
    dds_->flushBatch(true);  // the run's last states, before its end is announced
  }
  dds_->batch->waitForAcknowledgments(std::chrono::milliseconds(500));
  if (!stop_) {
    {
      std::lock_guard<std::mutex> lock(command_mutex_);  // no latency recorded meanwhile
      publishTiming();
    }
    dds_->events->publish(plant_->time(), "scenario_end", "", plant_->time());
    dds::ShutdownSignal::request();
  }
}

namespace {
// "median X us, p99 Y us" of a list of durations (after the run).
std::string quantiles(const std::vector<double>& us) {
  if (us.empty()) return "no samples";
  std::ostringstream o;
  o.precision(4);
  o << "median " << run_analysis::quantile(us, 0.5) << " us, p99 "
    << run_analysis::quantile(us, 0.99) << " us";
  return o.str();
}
}  // namespace

void SimComponent::runLockstep() {
  // Where a lockstep cycle goes: the plant's step, and the wait for the command (DDS both ways
  // plus the controller's step). Preallocated, reported at the end in the log.
  const auto expected = static_cast<size_t>(duration_ / plant_->timeStep()) + 16;
  step_us_.reserve(expected);
  wait_us_.reserve(expected);
  {
    std::lock_guard<std::mutex> step_lock(step_mutex_);
    lockstep_seq_ = 0;
    published_at_ = Clock::now();
    lockstep_running_ = true;
    stepWhileCommanded(0);  // intra-process: the whole run, here
  }
  // The steps run on the command's DDS thread (lockstepStep); this thread watches: it
  // re-publishes a state whose command does not come within 200 ms (a sample lost right after
  // matching must not stall the start) and reports a stall.
  bool stalled = false;
  long last_seq = -1;
  auto since = Clock::now();  // the last progress
  auto last_resend = since;
  std::unique_lock<std::mutex> lock(command_mutex_);
  while (!stop_ && !lockstep_done_) {
    command_cv_.wait_for(lock, std::chrono::milliseconds(200));  // woken by every command too
    if (stop_ || lockstep_done_) break;
    lock.unlock();
    const auto now = Clock::now();
    long seq;
    {
      std::lock_guard<std::mutex> step_lock(step_mutex_);
      seq = lockstep_seq_;
      // re-send only after 200 ms without progress, never on a wake-up by a command in flight
      if (seq == last_seq && now - since > std::chrono::milliseconds(200) &&
          now - last_resend > std::chrono::milliseconds(200)) {
        stepWhileCommanded(seq);  // its command may come inside the write (intra-process)
        dds_->flushBatch();       // stalled: what the plant did so far reaches the monitor
        last_resend = now;
      }
    }
    if (seq != last_seq) {
      last_seq = seq;
      since = now;
      if (stalled) {
        stalled = false;
        dds_->events->publish(plant_->time(), "deadline_recovered", "lockstep");
      }
    } else if (!stalled &&
               std::chrono::duration<double>(now - since).count() > options_.lockstep_stall_s) {
      stalled = true;
      dds_->events->publish(plant_->time(), "deadline_missed",
                            "lockstep: no command for state " + std::to_string(seq));
    }
    lock.lock();
  }
  lock.unlock();
  lockstep_running_ = false;
  std::lock_guard<std::mutex> step_lock(step_mutex_);  // no step in flight past this point
  std::cerr << "passid-sim: lockstep " << step_us_.size() << " steps; plant step "
            << quantiles(step_us_) << "; state-to-command " << quantiles(wait_us_) << "\n";
}

void SimComponent::runRealtime() {
  const double dt = plant_->timeStep();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
  const auto deadline = std::chrono::duration<double, std::milli>(options_.deadline_ms);
  long seq = 0;
  wait_us_.reserve(static_cast<size_t>(duration_ / dt) + 16);
  auto publish = [&](long k) {
    {
      std::lock_guard<std::mutex> lock(command_mutex_);
      publish_time_[static_cast<size_t>(k % kPublishRing)] = Clock::now();
      realtime_published_ = k;
    }
    publishState(k);
  };
  {
    std::lock_guard<std::mutex> lock(command_mutex_);
    command_time_ = Clock::now();  // the deadline starts with the loop
  }
  publish(seq);
  auto next = Clock::now() + period;
  const int nj = plant_->model().nj;
  if (!arm_.target())
    dds_->events->publish(plant_->time(), "disarmed",
                          "holding the posture until armed (passid arm)", arm_.ramp());
  while (!stop_) {
    std::this_thread::sleep_until(next);
    next += period;
    if (Clock::now() > next + 5 * period) next = Clock::now() + period;  // overrun: no burst
    dds_->params->applyPending(plant_->time());  // arm, disarm: between two steps
    bool fresh;
    {
      std::lock_guard<std::mutex> lock(command_mutex_);
      fresh = Clock::now() - command_time_ <= deadline;
      if (fresh) tau_ = command_tau_;
      // late: the plant steps state `seq` without the command computed from it
      if (command_seq_ != seq) ++late_commands_;
    }
    if (!fresh) {
      // safe mode: joint damping only, tau = -D qdot
      for (int i = 0; i < nj; ++i) tau_[i] = -options_.damping * plant_->v()[6 + i];
      if (!damping_) {
        damping_ = true;
        dds_->events->publish(plant_->time(), "damping_on",
                              "no valid command for " + std::to_string(options_.deadline_ms) +
                                  " ms (" + std::to_string(rejected_.total()) +
                                  " rejected so far)");
      }
    } else if (damping_) {
      damping_ = false;
      dds_->events->publish(plant_->time(), "damping_off", "commands are back");
    }
    // the torque source: the posture hold blended with the above by the arm weight
    const double was = arm_.weight();
    const double w = arm_.advance(dt);
    if (w < 1.0) {
      PostureHold::torque(hold_q_, plant_->q().segment(7, nj), plant_->v().segment(6, nj),
                          plant_->model().effort_limit, hold_tau_);
      ArmBlend::blend(w, tau_, hold_tau_, tau_);
    }
    if (w != was && !arm_.ramping())
      dds_->events->publish(plant_->time(), w == 1.0 ? "arm_ramp_done" : "disarm_ramp_done", "", w);
    plant_->step(tau_);
    afterStep();
    ++seq;
    publish(seq);
    if (plant_->time() >= duration_ - 1e-9) return;
  }
}

void SimComponent::publishTiming() {
  // "late_commands=N cycles=M rejected_commands=R state_to_command_p50_us=X
  // state_to_command_p99_us=Y" (the run summary reads it); lockstep: no step is ever taken
  // without its command
  std::ostringstream o;
  o << "late_commands=" << late_commands_ << " cycles=" << steps_.load()
    << " rejected_commands=" << rejected_.total();
  if (!wait_us_.empty())
    o << " state_to_command_p50_us=" << run_analysis::quantile(wait_us_, 0.5)
      << " state_to_command_p99_us=" << run_analysis::quantile(wait_us_, 0.99);
  dds_->events->publish(plant_->time(), "timing", o.str());
}

}  // namespace passid::sim_bridge
