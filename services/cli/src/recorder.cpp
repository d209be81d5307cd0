// Recorder: six TopicRecorders on one participant (four fed by the batch topics) and the writer
// thread that drains them.
#include "passid/cli/recorder.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>

#include "passid/cli/robot_description_file.hpp"
#include "passid/cli/topic_recorder.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/wbc_messages/state_messages.hpp"
#include "passid_msgs/BatchesPubSubTypes.h"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace passid::cli {
namespace {

namespace topics = dds::topics;

Point3 point(const msg::Vector3& v) {
  return {v.x(), v.y(), v.z()};
}
/// The base pose and twist of a message's four base fields.
template <typename Msg>
std::pair<Eigen::Matrix<double, 7, 1>, Eigen::Matrix<double, 6, 1>> base(const Msg& s) {
  std::pair<Eigen::Matrix<double, 7, 1>, Eigen::Matrix<double, 6, 1>> out;
  wbc_messages::readBase(s.base_position(), s.base_orientation(), s.base_linear_velocity(),
                         s.base_angular_velocity(), out.first, out.second);
  return out;
}
using Clock = std::chrono::steady_clock;

long long nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

std::string csvPath(const std::string& dir, const char* topic) {
  return (std::filesystem::path(dir) / (std::string(topic) + ".csv")).string();
}

}  // namespace

struct Recorder::EventWriter {
  explicit EventWriter(dds::Participant& p) : writer(p, topics::kEvents, topics::kEvents) {}
  dds::Writer<msg::EventPubSubType> writer;
};

Recorder::Recorder(const dds::ParticipantOptions& options, const std::string& dir,
                   std::size_t capacity) {
  std::filesystem::create_directories(dir);
  dds::ParticipantOptions o = options;
  if (o.name.empty()) o.name = "recorder";
  participant_ = std::make_unique<dds::Participant>(o);
  dds::Participant& p = *participant_;
  const std::size_t expected = 65536;
  run_.states.reserve(expected);
  run_.command_seqs.reserve(expected);
  run_.tanks.reserve(expected);
  run_.statuses.reserve(expected);

  auto states = std::make_unique<TopicRecorder<msg::RobotStatePubSubType>>(
      topics::kRobotState, csvPath(dir, topics::kRobotState), capacity, msg::RobotState{},
      [this](const msg::RobotState& s) {
        states_.fetch_add(1);
        if (s.flags() & msg::STATE_FALLEN) markFell(s.t());
      },
      [this](const msg::RobotState& s) {
        const auto [q, v] = base(s);
        run_.states.push_back(
            {s.seq(), s.t(), s.base_position().z(), s.flags(), point(s.base_position()), q, v});
      },
      [](const msg::RobotState& s) { return s.seq(); },
      [](const msg::RobotState& s) { return wbc_messages::stateProblem(s); });
  auto commands = std::make_unique<TopicRecorder<msg::JointCommandPubSubType>>(
      topics::kJointCommand, csvPath(dir, topics::kJointCommand), capacity, msg::JointCommand{},
      nullptr, [this](const msg::JointCommand& c) { run_.command_seqs.push_back(c.seq()); },
      [](const msg::JointCommand& c) { return c.seq(); },
      [](const msg::JointCommand& c) -> const char* {
        if (!std::isfinite(c.t())) return "non-finite time";
        if (c.nj() > c.tau().size()) return "joint count beyond the array";
        for (std::size_t i = 0; i < c.nj(); ++i)
          if (!std::isfinite(c.tau()[i])) return "non-finite torque";
        return nullptr;
      });
  auto tanks = std::make_unique<TopicRecorder<msg::TankStatePubSubType>>(
      topics::kTankState, csvPath(dir, topics::kTankState), capacity, msg::TankState{},
      [this](const msg::TankState& s) { tank_energy_.store(s.energy()); },
      [this](const msg::TankState& s) {
        run_.tanks.push_back({s.seq(), s.t(), s.energy(), s.alpha(), s.beta(), s.gamma(),
                              s.port_power(), s.h(), s.h_dot(), s.s(), s.s_paper(),
                              s.lambda_kp_min_eig(), s.mode()});
      },
      [](const msg::TankState& s) { return s.seq(); });
  msg::ControllerStatus status_prototype;
  status_prototype.active_tasks().reserve(32);
  status_prototype.active_contacts().reserve(8);
  auto statuses = std::make_unique<TopicRecorder<msg::ControllerStatusPubSubType>>(
      topics::kControllerStatus, csvPath(dir, topics::kControllerStatus), capacity,
      status_prototype, nullptr,
      [this](const msg::ControllerStatus& s) {
        const auto [q, v] = base(s);
        run_.statuses.push_back({s.seq(),
                                 s.t(),
                                 s.total_us(),
                                 s.force_desired(),
                                 s.force_measured(),
                                 s.com().x(),
                                 s.com().y(),
                                 s.com().z(),
                                 s.contact_residual(),
                                 s.plan_time(),
                                 s.step_status(),
                                 s.contact_lost(),
                                 point(s.com_reference()),
                                 point(s.left_sole()),
                                 point(s.right_sole()),
                                 point(s.left_sole_reference()),
                                 point(s.right_sole_reference()),
                                 s.base_estimated(),
                                 q,
                                 v});
      },
      [](const msg::ControllerStatus& s) { return s.seq(); });
  // the batches' readers feed them (idl/Batches.idl): a gap in a writer's first_index is that
  // many samples lost, of each topic the batch carries
  state_batches_ = std::make_unique<dds::Reader<msg::RobotStateBatchPubSubType>>(
      p, topics::kRobotStateBatch, topics::kTelemetryBatchProfile,
      [this, sink = states.get()](const msg::RobotStateBatch& b,
                                  const eprosima::fastdds::dds::SampleInfo& info) {
        sink->addLost(state_gaps_.arrived(info.sample_identity.writer_guid(), b.first_index(),
                                          b.states().size()));
        for (const msg::RobotState& s : b.states()) sink->offer(s);
        // the clock of the real-time factor: a batch arrives with its newest state, so the wall
        // time is paired with that state's t (with the first one's, the first batch would count
        // its 9 states before as taking no wall time)
        if (b.states().empty()) return;
        const long long now = nowNs();
        if (!clock_started_.load()) {  // this thread alone writes the clock
          first_wall_ns_.store(now);
          first_t_.store(b.states().back().t());
          clock_started_.store(true);
        }
        last_wall_ns_.store(now);
        last_t_.store(b.states().back().t());
      });
  controller_batches_ = std::make_unique<dds::Reader<msg::ControllerBatchPubSubType>>(
      p, topics::kControllerBatch, topics::kTelemetryBatchProfile,
      [this, c = commands.get(), k = tanks.get(), st = statuses.get()](
          const msg::ControllerBatch& b, const eprosima::fastdds::dds::SampleInfo& info) {
        const std::uint64_t lost = controller_gaps_.arrived(
            info.sample_identity.writer_guid(), b.first_index(), b.commands().size(), b.last(),
            b.commands().empty() ? 0 : b.commands().back().seq());
        c->addLost(lost), k->addLost(lost), st->addLost(lost);
        for (const msg::JointCommand& x : b.commands()) c->offer(x);
        for (const msg::TankState& x : b.tanks()) k->offer(x);
        for (const msg::ControllerStatus& x : b.statuses()) st->offer(x);
      });
  sinks_.push_back(std::move(states));
  sinks_.push_back(std::move(commands));
  sinks_.push_back(std::move(tanks));
  sinks_.push_back(std::move(statuses));
  sinks_.push_back(std::make_unique<TopicRecorder<msg::PassivityReportPubSubType>>(
      p, topics::kPassivityReport, topics::kPassivityReport, csvPath(dir, topics::kPassivityReport),
      4096, msg::PassivityReport{}, nullptr, [this](const msg::PassivityReport& r) {
        run_.last_report = ReportRow{r.t(),
                                     r.independent_margin(),
                                     r.independent_violations(),
                                     r.independent_checked(),
                                     r.consistency_violations(),
                                     r.tank_violations(),
                                     r.samples()};
      }));
  sinks_.push_back(std::make_unique<TopicRecorder<msg::EventPubSubType>>(
      p, topics::kEvents, topics::kEvents, csvPath(dir, topics::kEvents), 1024, msg::Event{},
      [this](const msg::Event& e) { onEvent(e); },
      [this](const msg::Event& e) {
        run_.events.push_back(
            {e.t(), e.source().to_string(), e.kind().to_string(), e.text().to_string(), e.value()});
      }));
  events_ = std::make_unique<EventWriter>(p);
  // the robot as the plant describes it, once (transient local): what a replay draws
  description_ = std::make_unique<dds::Reader<msg::RobotDescriptionPubSubType>>(
      p, topics::kRobotDescription, topics::kRobotDescription,
      [this, dir](const msg::RobotDescription& d, const eprosima::fastdds::dds::SampleInfo&) {
        if (description_written_.exchange(true)) return;
        if (const std::string why = writeRobotDescription(dir, d); !why.empty()) {
          std::lock_guard<std::mutex> l(description_error_mutex_);
          description_error_ = why;
        }
      });
  writer_ = std::thread([this] { writerLoop(); });
}

Recorder::~Recorder() {
  try {
    finish();
  } catch (...) {
  }
}

bool Recorder::readyOnceMatched() {
  if (ready_sent_) return true;
  if (state_batches_->matched() < 1 || controller_batches_->matched() < 1) return false;
  msg::Event e;
  e.t(0.0);
  e.source("recorder");
  e.kind("ready");
  e.text(
      "recording robot_state joint_command tank_state controller_status passivity_report events");
  ready_sent_ = events_->writer.write(e);
  return ready_sent_;
}

void Recorder::markFell(double t) {
  double none = -1.0;
  fell_at_.compare_exchange_strong(none, t);
}

void Recorder::onEvent(const msg::Event& e) {
  if (std::strcmp(e.kind().c_str(), "scenario_end") == 0) scenario_end_.store(true);
  if (std::strcmp(e.kind().c_str(), "fell") == 0) markFell(e.t());
}

std::string Recorder::writeError() const {
  for (const auto& sink : sinks_)
    if (std::string e = sink->writeError(); !e.empty()) return e;
  std::lock_guard<std::mutex> l(description_error_mutex_);
  return description_error_;
}

RecorderProgress Recorder::progress() const {
  RecorderProgress p;
  p.states = states_.load();
  p.any_state = clock_started_.load();
  p.sim_time = last_t_.load();
  if (p.any_state) p.wall_time = static_cast<double>(nowNs() - first_wall_ns_.load()) * 1e-9;
  p.tank_energy = tank_energy_.load();
  return p;
}

void Recorder::writerLoop() {
  while (!stop_.load()) {
    std::size_t n = 0;
    for (auto& sink : sinks_) n += sink->drain();
    if (n == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

RecordedRun Recorder::finish() {
  if (finished_.exchange(true)) return run_;
  state_batches_.reset();  // no batch callback runs past this point
  controller_batches_.reset();
  for (auto& sink : sinks_) sink->stopReading();
  description_.reset();
  stop_.store(true);
  if (writer_.joinable()) writer_.join();
  for (auto& sink : sinks_) {
    sink->drain();
    sink->close();
    run_.topics.push_back(sink->stats());
  }
  run_.write_error = writeError();
  run_.unfinished_command_ends = controller_gaps_.unfinishedEnds();
  events_.reset();
  const double wall = static_cast<double>(last_wall_ns_.load() - first_wall_ns_.load()) * 1e-9;
  run_.wall_time_s = states_.load() > 0 ? wall : 0.0;
  run_.real_time_factor = wall > 0.0 ? (last_t_.load() - first_t_.load()) / wall : 0.0;
  return run_;
}

}  // namespace passid::cli
