// The run recorder on real DDS: every sample of a few hundred reaches its CSV file, none dropped.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "passid/cli/recorder.hpp"
#include "passid/cli/run_folder.hpp"
#include "passid/cli/run_summary.hpp"
#include "passid/cli/sample_ring.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid_msgs/BatchesPubSubTypes.h"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace pc = passid::cli;
namespace pd = passid::dds;
namespace pm = passid::msg;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

constexpr int kDomain = 121;  // this test's own domain (cli_run tests use 121..130)

pd::ParticipantOptions options(const std::string& name) {
  pd::ParticipantOptions o;
  o.name = name;
  o.domain = kDomain;
  return o;
}

template <class F>
bool waitUntil(F&& f, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!f()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream f(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l);
  return out;
}

std::size_t columns(const std::string& line) {
  std::size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++n;
  }
  return n;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("passid_cli_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

}  // namespace

TEST(SampleRing, DropsAndCountsWhenFull) {
  pc::SampleRing<int> ring(4, 0);
  for (int k = 0; k < 6; ++k) ring.push(k);
  EXPECT_EQ(ring.dropped(), 2u);
  std::vector<int> got;
  EXPECT_EQ(ring.drain([&](int x) { got.push_back(x); }), 4u);
  EXPECT_EQ(got, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(ring.push(9));
  EXPECT_EQ(ring.drain([&](int x) { got.push_back(x); }), 1u);
  EXPECT_EQ(got.back(), 9);
}

TEST(Recorder, WritesEveryTopicSampleToCsvAndNoneIsDropped) {
  const fs::path dir = freshDir("recorder");
  pc::makeRunFolder(dir.string());
  for (const char* sub : {"topics", "logs", "plots"}) EXPECT_TRUE(fs::is_directory(dir / sub));

  pd::Participant tool(options("tool"));
  std::mutex m;
  std::vector<std::string> seen_events;
  pd::Reader<pm::EventPubSubType> event_reader(
      tool, pd::topics::kEvents, pd::topics::kEvents,
      [&](const pm::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        seen_events.push_back(e.source().to_string() + ":" + e.kind().to_string());
      });

  pc::Recorder recorder(options("recorder"), (dir / "topics").string());
  // not ready while no writer of the 1 kHz topics is there
  std::this_thread::sleep_for(300ms);
  EXPECT_FALSE(recorder.readyOnceMatched());

  // the 1 kHz topics reach the recorder in batches, as the sim and the controller send them
  pd::Writer<pm::RobotStateBatchPubSubType> states(tool, pd::topics::kRobotStateBatch,
                                                   pd::topics::kTelemetryBatchProfile);
  pd::Writer<pm::ControllerBatchPubSubType> cycles(tool, pd::topics::kControllerBatch,
                                                   pd::topics::kTelemetryBatchProfile);
  pd::Writer<pm::PassivityReportPubSubType> reports(tool, pd::topics::kPassivityReport,
                                                    pd::topics::kPassivityReport);
  pd::Writer<pm::EventPubSubType> events(tool, pd::topics::kEvents, pd::topics::kEvents);
  ASSERT_TRUE(states.waitForReaders(1, 10s));
  ASSERT_TRUE(cycles.waitForReaders(1, 10s));
  ASSERT_TRUE(reports.waitForReaders(1, 10s));
  ASSERT_TRUE(events.waitForReaders(2, 10s));  // the recorder and our own reader
  ASSERT_TRUE(waitUntil([&] { return recorder.readyOnceMatched(); }, 10s));
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return std::find(seen_events.begin(), seen_events.end(), "recorder:ready") !=
               seen_events.end();
      },
      10s));
  std::this_thread::sleep_for(300ms);  // samples right after matching can be lost

  constexpr int kSamples = 400, kJoints = 32;
  pm::RobotState s;
  s.nj(kJoints);
  s.n_wrenches(4);
  pm::JointCommand c;
  c.nj(kJoints);
  pm::TankState tank;
  pm::ControllerStatus status;
  status.active_tasks({"com", "posture"});
  status.active_contacts({"left_foot", "right_foot"});
  pm::RobotStateBatch state_batch;
  pm::ControllerBatch cycle_batch;
  std::uint64_t states_batched = 0, cycles_batched = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double t = 0.001 * k;
    s.seq(k);
    s.t(t);
    s.base_position().z(1.02);
    s.q()[3] = 0.5 * t;
    state_batch.states().push_back(s);
    if (k == 200) state_batch.states().push_back(s);  // sent again: a repeat, not a new sample
    c.seq(k);
    c.t(t);
    c.tau()[0] = -t;
    cycle_batch.commands().push_back(c);
    tank.seq(k);
    tank.t(t);
    tank.energy(3.0 - t);
    tank.alpha(1.0);
    tank.beta(1.0);
    tank.gamma(1.0);
    tank.e_min(0.1);
    tank.e_max(5.0);
    cycle_batch.tanks().push_back(tank);
    status.seq(k);
    status.t(t);
    status.total_us(100.0 + k % 10);
    status.force_desired(0.0);
    status.force_measured(0.1);
    cycle_batch.statuses().push_back(status);
    if (cycle_batch.commands().size() == pd::topics::kTelemetryBatch || k == kSamples - 1) {
      state_batch.first_index(states_batched);
      states_batched += state_batch.states().size();
      ASSERT_TRUE(states.write(state_batch));
      state_batch.states().clear();
      cycle_batch.first_index(cycles_batched);
      cycles_batched += cycle_batch.commands().size();
      ASSERT_TRUE(cycles.write(cycle_batch));
      cycle_batch.commands().clear();
      cycle_batch.tanks().clear();
      cycle_batch.statuses().clear();
    }
    if (k % 40 == 0) {
      pm::PassivityReport r;
      r.t(t);
      r.seq(k);
      r.samples(k);
      ASSERT_TRUE(reports.write(r));
    }
    std::this_thread::sleep_for(500us);
  }
  cycle_batch.first_index(cycles_batched);
  cycle_batch.last(true);  // the controller's clean end: an empty last batch
  ASSERT_TRUE(cycles.write(cycle_batch));
  pm::Event end;
  end.t(0.4);
  end.source("sim");
  end.kind("scenario_end");
  end.text("a, \"quoted\" text");
  ASSERT_TRUE(events.write(end));
  ASSERT_TRUE(waitUntil([&] { return recorder.scenarioEnded(); }, 10s));
  EXPECT_TRUE(waitUntil([&] { return recorder.progress().states == kSamples + 1; }, 10s));
  EXPECT_NEAR(recorder.progress().sim_time, 0.001 * (kSamples - 1), 1e-12);
  EXPECT_NEAR(recorder.progress().tank_energy, 3.0 - 0.001 * (kSamples - 1), 1e-12);
  std::this_thread::sleep_for(300ms);  // the last telemetry samples in flight
  const pc::RecordedRun run = recorder.finish();

  ASSERT_EQ(run.topics.size(), 6u);
  EXPECT_TRUE(run.unfinished_command_ends.empty());  // the stream ended with its last batch
  for (const pc::TopicStats& t : run.topics) {
    SCOPED_TRACE(t.topic);
    EXPECT_EQ(t.lost, 0u);
    EXPECT_EQ(t.dropped, 0u);
    EXPECT_EQ(t.seq_gaps, 0u);
    EXPECT_EQ(t.written, t.received);
    const auto rows = lines(t.file);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.size(), t.written + 1);  // header + one row per sample
    for (const auto& row : rows) EXPECT_EQ(columns(row), columns(rows[0]));
    if (t.topic == "robot_state") {
      EXPECT_EQ(t.received, static_cast<std::uint64_t>(kSamples) + 1);
      EXPECT_EQ(t.repeated, 1u);  // the re-sent state, not a new sample
    }
    if (t.topic == "joint_command" || t.topic == "tank_state" || t.topic == "controller_status") {
      EXPECT_EQ(t.received, static_cast<std::uint64_t>(kSamples));
      EXPECT_EQ(t.repeated, 0u);
    }
  }
  const auto state_rows = lines(dir / "topics" / "robot_state.csv");
  EXPECT_EQ(state_rows[0].rfind("seq,t,nj,base_px,base_py,base_pz", 0), 0u);
  EXPECT_NE(state_rows[0].find(",q31,"), std::string::npos);
  EXPECT_NE(state_rows[0].find(",wrench3_nz,"), std::string::npos);
  EXPECT_EQ(state_rows[1].rfind("0,0,32,0,0,1.02", 0), 0u);
  const auto event_rows = lines(dir / "topics" / "events.csv");
  ASSERT_EQ(event_rows.size(), 3u);  // header, the recorder's own ready, the scenario end
  EXPECT_EQ(event_rows[1].rfind("0,\"recorder\",\"ready\"", 0), 0u) << event_rows[1];
  EXPECT_EQ(event_rows[2], "0.4,\"sim\",\"scenario_end\",\"a, \"\"quoted\"\" text\",0");
  EXPECT_EQ(lines(dir / "topics" / "passivity_report.csv").size(), 11u);

  // The summary of the recorded data (the analysis of planner_bridge on the force scenario).
  EXPECT_EQ(run.states.size(), static_cast<std::size_t>(kSamples) + 1);  // the repeat is recorded
  const pc::CommandCheck check = pc::checkCommandsPerState(run);
  EXPECT_EQ(check.states, static_cast<std::uint64_t>(kSamples - 1));
  EXPECT_EQ(check.not_sent, 0u);
  EXPECT_EQ(check.duplicate, 0u);
  const auto scenario = passid::scenario::loadScenario(std::string(PASSID_CONFIG_DIR) +
                                                       "/scenarios/force_contact.yaml");
  const nlohmann::json summary = pc::summaryJson(scenario, run, "", "scenario_end");
  pc::writeJsonFile((dir / "summary.json").string(), summary);
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  for (const char* key : {"fell",
                          "fall_time",
                          "force_rms_10n",
                          "force_rms_30n",
                          "contact_loss_detect_delay",
                          "tank_min",
                          "tank_max",
                          "independent_violations",
                          "independent_margin_min",
                          "consistency_violations",
                          "storage_min",
                          "lambda_kp_min_eig",
                          "step_time_median_us",
                          "step_time_p99_us",
                          "real_time_factor",
                          "mode",
                          "samples",
                          "dropped_samples",
                          "commands_per_state",
                          "duration"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["dropped_samples"], 0);
  EXPECT_EQ(summary["fell"], false);
  EXPECT_TRUE(summary["fall_time"].is_null());
  EXPECT_EQ(summary["mode"], "passive");
  EXPECT_TRUE(summary["commands_per_state"]["ok"].get<bool>());
  EXPECT_NEAR(summary["tank_min"].get<double>(), 3.0 - 0.001 * (kSamples - 1), 1e-9);
  EXPECT_DOUBLE_EQ(summary["tank_max"].get<double>(), 3.0);
  EXPECT_GE(summary["step_time_median_us"].get<double>(), 100.0);
  EXPECT_LE(summary["step_time_p99_us"].get<double>(), 109.0);
  // no monitor.json: not checked to the end; the last report is kept as partial, never as 0
  EXPECT_EQ(summary["passivity_source"], "none");
  EXPECT_FALSE(summary["passivity_checked"].get<bool>());
  EXPECT_TRUE(summary["independent_violations"].is_null());
  EXPECT_TRUE(summary["consistency_violations"].is_null());
  EXPECT_EQ(summary["passivity_partial_report"]["independent_violations"], 0);
  EXPECT_NEAR(summary["duration"].get<double>(), 0.001 * (kSamples - 1), 1e-9);
  EXPECT_GT(summary["real_time_factor"].get<double>(), 0.0);
  fs::remove_all(dir);
}

// A state without a recorded command: lost by the recorder as far as joint_command's writer
// sequence numbers account for it (`lost`), else not sent by the controller (before it started,
// or while it was stopped), wherever the gap is.
TEST(CommandCheck, LostCommandsAreTheWritersGapsTheRestWereNotSent) {
  pc::RecordedRun run;
  for (std::uint64_t k = 0; k <= 20; ++k) run.states.push_back({k, 0.001 * k, 1.0, 0, {}});
  for (std::uint64_t k = 3; k <= 20; ++k)
    if (k < 8 || k > 11) run.command_seqs.push_back(k);  // 8..11: lost, or not sent
  pc::TopicStats commands;
  commands.topic = "joint_command";
  run.topics.push_back(commands);
  pc::CommandCheck check = pc::checkCommandsPerState(run);
  EXPECT_EQ(check.states, 20u);           // the last state's command may still be on its way
  EXPECT_EQ(check.lost_by_recorder, 0u);  // the writer's sequence numbers have no gap
  EXPECT_EQ(check.not_sent, 7u);          // 0, 1, 2 and 8..11
  run.topics.back().lost = 4;             // the writer wrote 4 that never arrived
  check = pc::checkCommandsPerState(run);
  EXPECT_EQ(check.lost_by_recorder, 4u);
  EXPECT_EQ(check.not_sent, 3u);
  run.command_seqs.insert(run.command_seqs.begin(), {0, 1, 2});
  run.command_seqs.push_back(5);  // a command sent twice
  check = pc::checkCommandsPerState(run);
  EXPECT_EQ(check.not_sent, 0u);
  EXPECT_EQ(check.lost_by_recorder, 4u);
  EXPECT_EQ(check.duplicate, 1u);
  EXPECT_EQ(check.in_unsent_batch, 0u);
  // a controller killed after its batch ending with seq 7: 8..11 went in its unsent batch or
  // were never sent; states a batch (10 cycles) after it cannot be in that batch
  run.command_seqs.erase(std::remove_if(run.command_seqs.begin(), run.command_seqs.end(),
                                        [](std::uint64_t k) { return k == 18 || k == 19; }),
                         run.command_seqs.end());
  run.topics.back().lost = 0;
  run.unfinished_command_ends = {7};
  check = pc::checkCommandsPerState(run);
  EXPECT_EQ(check.in_unsent_batch, 4u);  // 8..11 (<= 7 + 9 = 16)
  EXPECT_EQ(check.not_sent, 2u);         // 18, 19
  EXPECT_EQ(check.lost_by_recorder, 0u);
}

// What a writer batched before it knew of the recorder is lost to the record, and counted: a
// writer's batches number what they carry from 0 (first_index), so the first batch that
// reaches the recorder says how many came before it. So does a batch lost on the way.
TEST(Recorder, WhatAWriterSentBeforeItMatchedTheRecorderIsCountedLost) {
  const fs::path dir = freshDir("recorder_late");
  pc::makeRunFolder(dir.string());
  pd::ParticipantOptions o = options("tool");
  o.domain = 128;  // not the other recorder test's domain: ctest may run them side by side
  pd::Participant tool(o);
  pd::Writer<pm::ControllerBatchPubSubType> cycles(tool, pd::topics::kControllerBatch,
                                                   pd::topics::kTelemetryBatchProfile);
  pm::ControllerBatch b;
  std::uint64_t batched = 0;
  auto send = [&](int from, int to, bool deliver) {  // cycles [from, to) in one batch
    b.commands().clear(), b.tanks().clear(), b.statuses().clear();
    for (int k = from; k < to; ++k) {
      pm::JointCommand c;
      c.nj(4);
      c.seq(k);
      b.commands().push_back(c);
      pm::TankState tank;
      tank.seq(k);
      b.tanks().push_back(tank);
      pm::ControllerStatus st;
      st.seq(k);
      b.statuses().push_back(st);
    }
    b.first_index(batched);
    batched += static_cast<std::uint64_t>(to - from);
    return !deliver || cycles.write(b);  // not delivered: as if lost on the way
  };
  ASSERT_TRUE(send(0, 5, true));  // no reader yet: sent to no one
  o.name = "recorder";
  pc::Recorder recorder(o, (dir / "topics").string());
  // both sides of the match: the writer's (it sends to the recorder) and the recorder's (it
  // takes what the writer sends), with the sim's batch writer the recorder waits for too
  pd::Writer<pm::RobotStateBatchPubSubType> states(tool, pd::topics::kRobotStateBatch,
                                                   pd::topics::kTelemetryBatchProfile);
  ASSERT_TRUE(cycles.waitForReaders(1, 10s));
  ASSERT_TRUE(waitUntil([&] { return recorder.readyOnceMatched(); }, 10s));
  ASSERT_TRUE(send(5, 15, true));
  ASSERT_TRUE(send(15, 18, false));  // 3 lost
  ASSERT_TRUE(send(18, 20, true));
  std::this_thread::sleep_for(500ms);  // delivery, not a timing check
  const pc::RecordedRun run = recorder.finish();
  for (const char* topic : {"joint_command", "tank_state", "controller_status"}) {
    SCOPED_TRACE(topic);
    const auto t = std::find_if(run.topics.begin(), run.topics.end(),
                                [&](const pc::TopicStats& s) { return s.topic == topic; });
    ASSERT_NE(t, run.topics.end());
    EXPECT_EQ(t->received, 12u);
    EXPECT_EQ(t->lost, 8u);      // 5 before the recorder, 3 on the way
    EXPECT_EQ(t->seq_gaps, 3u);  // the samples' own seq: 15..17 missing after the first received
  }
  // no `last` batch: the stream ended as a killed controller's does, after seq 19
  EXPECT_EQ(run.unfinished_command_ends, std::vector<std::uint64_t>{19});
  fs::remove_all(dir);
}
