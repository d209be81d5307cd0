// Issue #20, reports that tell the truth: `passid run` (the four services and the recorder,
// real processes on loopback) with a process killed or stopped, a buggy peer on the domain, a
// runtime mode switch, a full disk. The summary must say what the recorded data says: the
// robot's height from every robot_state, a command not sent as not sent, the mode as it was, a
// missing monitor as "not checked", a bad sample kept out of the data, a stall as a stall, a
// write error as an incomplete run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "integration_util.hpp"
#include "passid/cli/child_process.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/sim_bridge/plant_config.hpp"
#include "passid_msgs/BatchesPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"

namespace fs = std::filesystem;
namespace pd = passid::dds;
namespace pm = passid::msg;
using nlohmann::json;
using passid::itest::Clock;
using namespace std::chrono_literals;

namespace {

const std::string kConfig = PASSID_CONFIG_DIR;
const std::string kServices = PASSID_SERVICES_DIR;
const std::string kForce = kConfig + "/scenarios/force_contact.yaml";

json readJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

/// The pid of the service `exe` that `passid run` started on `domain` (0 if none).
int pidOf(const std::string& exe, int domain) {
  const std::string cmd =
      "pgrep -f '" + exe + " --config .* --domain " + std::to_string(domain) + " '";
  FILE* p = ::popen(cmd.c_str(), "r");
  int pid = 0;
  if (p != nullptr) {
    if (std::fscanf(p, "%d", &pid) != 1) pid = 0;
    ::pclose(p);
  }
  return pid;
}

/// A `passid run` of the force scenario in the background, and a reader of its robot_state.
class PassidRun {
 public:
  PassidRun(const fs::path& out, int domain, std::vector<std::string> extra)
      : out_(out), domain_(domain), participant_({.name = "fault_test", .domain = domain}) {
    fs::remove_all(out_);
    states_ = std::make_unique<pd::Reader<pm::RobotStatePubSubType>>(
        participant_, pd::topics::kRobotState, pd::topics::kRobotState,
        [this](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
          if (std::isfinite(s.t()) && s.t() < 1e6) t_.store(s.t());
          last_seq_.store(s.seq());
        });
    std::vector<std::string> argv = {
        kServices + "/passid",  "run",    kForce, "--out", out_.string(), "--domain",
        std::to_string(domain), "--quiet"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    fs::create_directories(out_.parent_path());
    // the log beside the test's own files: the run folder may be on a full disk
    log_ = fs::path(::testing::TempDir()) /
           ("passid_reports_" + std::to_string(::getpid()) + "_" + std::to_string(domain) + ".log");
    child_ = std::make_unique<passid::cli::ChildProcess>("passid", argv, log_.string());
  }
  ~PassidRun() {
    for (const char* exe : {"passid-controller", "passid-monitor"})
      if (const int pid = pidOf(exe, domain_); pid > 0) ::kill(pid, SIGCONT);
    child_.reset();
    if (!::testing::Test::HasFailure()) {  // kept for a look when the test failed
      std::error_code ec;
      fs::remove_all(out_, ec);
      fs::remove(log_, ec);
    }
  }

  /// Waits (bounded) until the plant's time passes `t`; false on timeout or a finished run.
  bool waitSimTime(double t, double timeout_s = 60.0) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end && t_.load() < t) {
      if (child_->poll()) return false;
      std::this_thread::sleep_for(5ms);
    }
    return t_.load() >= t;
  }
  /// Waits (bounded) for `passid run` to end; its exit code (-1 on timeout: then it is killed).
  int wait(double timeout_s) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
      if (child_->poll()) return child_->exitCode();
      std::this_thread::sleep_for(20ms);
    }
    child_->stop();
    return -1;
  }
  int signal(const std::string& exe, int sig) {
    const int pid = pidOf(exe, domain_);
    if (pid > 0) ::kill(pid, sig);
    return pid;
  }
  std::string log() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  json summary() const { return readJson(out_ / "summary.json"); }
  pd::Participant& participant() { return participant_; }
  std::uint64_t lastSeq() const { return last_seq_.load(); }
  const fs::path& out() const { return out_; }

 private:
  fs::path out_, log_;
  int domain_;
  pd::Participant participant_;
  std::unique_ptr<pd::Reader<pm::RobotStatePubSubType>> states_;
  std::unique_ptr<passid::cli::ChildProcess> child_;
  std::atomic<double> t_{0.0};
  std::atomic<std::uint64_t> last_seq_{0};
};

/// The base_pz column of a recorded robot_state.csv: its minimum, and whether any row has a
/// non-finite value.
std::pair<double, bool> recordedBaseHeight(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::size_t column = 0;
  {
    std::stringstream h(header);
    std::size_t k = 0;
    for (std::string name; std::getline(h, name, ','); ++k)
      if (name == "base_pz") column = k;
  }
  double min = std::numeric_limits<double>::infinity();
  bool non_finite = false;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    std::size_t k = 0;
    for (std::string cell; std::getline(row, cell, ','); ++k) {
      if (cell == "nan" || cell == "-nan" || cell == "inf" || cell == "-inf") non_finite = true;
      if (k == column) min = std::min(min, std::stod(cell));
    }
  }
  return {min, non_finite};
}

fs::path tempDir(const std::string& name) {
  return fs::path(::testing::TempDir()) /
         ("passid_reports_" + name + "_" + std::to_string(::getpid()));
}

}  // namespace

// The controller and the monitor SIGKILLed in real time: the plant goes on (damping) and the
// robot sinks; the summary's height is the recorded states' minimum, the fall follows it, and
// the passivity verdict is "not checked", never "0 violations".
TEST(TruthfulReports, AKilledControllerAndMonitorAreNotReportedAsAHealthyRun) {
  PassidRun run(tempDir("killed"), 221, {"--mode", "realtime", "--set", "duration=20"});
  ASSERT_TRUE(run.waitSimTime(3.0)) << run.log();
  ASSERT_GT(run.signal("passid-monitor", SIGKILL), 0);
  ASSERT_GT(run.signal("passid-controller", SIGKILL), 0);
  EXPECT_EQ(run.wait(60.0), 1) << run.log();  // a service stopped on its own
  const json s = run.summary();
  const auto [recorded_min, non_finite] = recordedBaseHeight(run.out() / "topics/robot_state.csv");
  const double ground =
      passid::sim_bridge::loadPlantConfig(kConfig + "/sim/talos_plant.yaml", {}).ground.height;
  EXPECT_FALSE(non_finite);
  EXPECT_NEAR(s["min_base_height"].get<double>(), recorded_min - ground, 1e-6) << s.dump(1);
  const double fall_height = 0.6;  // force_contact.yaml's monitor.fall_height
  EXPECT_EQ(s["fell"].get<bool>(), recorded_min - ground < fall_height) << s["fall_reason"];
  EXPECT_FALSE(s["passivity_checked"].get<bool>());
  EXPECT_TRUE(s["independent_violations"].is_null()) << s["independent_violations"];
  EXPECT_FALSE(s["complete"].get<bool>());
  EXPECT_NE(run.log().find("passivity: NOT CHECKED"), std::string::npos) << run.log();
  // the states after the kill had no command: not sent, not "lost by the recorder"; those of
  // the batch the killed controller never sent (at most 9 cycles) are told apart as unknown
  EXPECT_GT(s["commands_per_state"]["not_sent"].get<long>(), 0) << s["commands_per_state"];
  EXPECT_LE(s["commands_per_state"]["in_unsent_batch"].get<long>(), pd::topics::kTelemetryBatch - 1)
      << s["commands_per_state"];
  EXPECT_EQ(s["commands_per_state"]["lost_by_recorder"].get<long>(),
            std::min<long>(s["topics"]["joint_command"]["lost"].get<long>() +
                               s["topics"]["joint_command"]["dropped"].get<long>(),
                           s["commands_per_state"]["lost_by_recorder"].get<long>()));
}

// The controller stopped for 0.2 s in real time: the ~200 states it never answered are commands
// not sent; lost_by_recorder is what the controller's writer sequence numbers say was lost. The
// robot sags under the sim's damping meanwhile and is caught again (0.3 s is not survived:
// tests/faults/README.md).
TEST(TruthfulReports, CommandsAStoppedControllerNeverSentAreNotCountedAsLost) {
  PassidRun run(tempDir("stopped"), 222, {"--mode", "realtime", "--set", "duration=6"});
  ASSERT_TRUE(run.waitSimTime(2.0)) << run.log();
  ASSERT_GT(run.signal("passid-controller", SIGSTOP), 0);
  std::this_thread::sleep_for(200ms);
  run.signal("passid-controller", SIGCONT);
  EXPECT_EQ(run.wait(60.0), 0) << run.log();
  const json s = run.summary();
  EXPECT_FALSE(s["fell"].get<bool>()) << s["min_base_height"];
  const json& c = s["commands_per_state"];
  EXPECT_GE(c["not_sent"].get<long>(), 100) << c << s["topics"].dump(1);
  EXPECT_LE(c["lost_by_recorder"].get<long>(),
            s["topics"]["joint_command"]["lost"].get<long>() +
                s["topics"]["joint_command"]["dropped"].get<long>());
  EXPECT_EQ(s["dropped_samples"].get<long>(),
            s["recorder_queue_drops"].get<long>() + s["lost_samples"].get<long>());
}

// A buggy peer publishes a robot_state with NaN joints and one with a seq a billion ahead, on
// robot_state (the controller's input) and robot_state_batch (the recorder's and the monitor's);
// the operator switches the controller to classic mid-run. The NaN row and the jump stay out of the
// data (robot_state.rejected.csv), the loss count stays true, the run goes to its end, and the
// summary's mode says when it changed.
TEST(TruthfulReports, BadSamplesStayOutOfTheDataAndTheModeIsReportedAsItWas) {
  PassidRun run(tempDir("peer"), 223, {"--set", "duration=4"});
  pd::Writer<pm::RobotStatePubSubType> hostile(run.participant(), pd::topics::kRobotState,
                                               pd::topics::kRobotState);
  pd::Writer<pm::RobotStateBatchPubSubType> hostile_batches(
      run.participant(), pd::topics::kRobotStateBatch, pd::topics::kTelemetryBatchProfile);
  ASSERT_TRUE(run.waitSimTime(1.0)) << run.log();
  pm::RobotState bad;
  bad.nj(32);
  bad.seq(run.lastSeq() + 1);
  bad.t(1.0);
  bad.base_orientation().w(1.0);
  bad.imu_orientation().w(1.0);
  bad.q()[3] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(hostile.write(bad));
  pm::RobotState ahead = bad;
  ahead.q()[3] = 0.0;
  ahead.seq(run.lastSeq() + 1000000000ull);
  ASSERT_TRUE(hostile.write(ahead));
  pm::RobotStateBatch batch;
  batch.first_index(0);
  batch.states({bad, ahead});
  ASSERT_TRUE(hostile_batches.waitForReaders(2, std::chrono::seconds(10)));  // recorder, monitor
  ASSERT_TRUE(hostile_batches.write(batch));
  ASSERT_TRUE(run.waitSimTime(2.0)) << run.log();
  const std::string param = kServices + "/passid param set controller mode classic --domain 223";
  EXPECT_TRUE(passid::itest::run(param)) << param;
  EXPECT_EQ(run.wait(120.0), 0) << run.log();
  const json s = run.summary();
  EXPECT_EQ(s["end_reason"], "scenario_end");
  const json& st = s["topics"]["robot_state"];
  EXPECT_EQ(st["invalid"].get<long>(), 1) << st;
  EXPECT_EQ(st["implausible"].get<long>(), 1) << st;
  // the monitor refused the jump too (dds::SeqGate), instead of calling the real states stale
  EXPECT_EQ(s["monitor"]["implausible_samples"].get<long>(), 1) << s["monitor"].dump(1);
  EXPECT_LE(s["dropped_samples"].get<long>(), s["samples"].get<long>() / 100) << s["topics"];
  EXPECT_LE(st["seq_gaps"].get<long>(), 4500) << st;  // not a billion
  EXPECT_FALSE(recordedBaseHeight(run.out() / "topics/robot_state.csv").second);
  std::ifstream rejected(st["rejected_file"].get<std::string>());
  std::string header, row1, row2;
  std::getline(rejected, header);
  std::getline(rejected, row1);
  std::getline(rejected, row2);
  EXPECT_EQ(header.rfind("reason,seq,t,", 0), 0u) << header;
  EXPECT_EQ(row1.rfind("non-finite joint value,", 0), 0u) << row1;
  EXPECT_EQ(row2.rfind("seq jump,", 0), 0u) << row2;
  EXPECT_EQ(s["mode"], "passive");
  ASSERT_EQ(s["mode_changes"].size(), 1u) << s["mode_changes"];
  EXPECT_EQ(s["mode_changes"][0]["mode"], "classic");
  EXPECT_GT(s["mode_changes"][0]["t"].get<double>(), 2.0);
  EXPECT_NE(run.log().find("mode passive (classic from "), std::string::npos) << run.log();
}

// A lockstep run whose controller is stopped: the sim re-sends its state every 200 ms, which is
// no progress; the run ends after --stall-timeout as a stall (exit 1), not never.
TEST(TruthfulReports, AStalledLockstepRunEndsAfterTheStallTimeout) {
  PassidRun run(tempDir("stall"), 224, {"--stall-timeout", "3", "--set", "duration=30"});
  ASSERT_TRUE(run.waitSimTime(1.0)) << run.log();
  ASSERT_GT(run.signal("passid-controller", SIGSTOP), 0);
  const auto stopped = Clock::now();
  const int code = run.wait(30.0);
  const double waited = std::chrono::duration<double>(Clock::now() - stopped).count();
  run.signal("passid-controller", SIGCONT);
  EXPECT_EQ(code, 1) << run.log();
  EXPECT_GE(waited, 3.0);
  EXPECT_NE(run.log().find("no progress in sim time for 3 s"), std::string::npos) << run.log();
  EXPECT_EQ(run.summary()["end_reason"], "stalled");
  EXPECT_FALSE(run.summary()["complete"].get<bool>());
}

// A run folder on a 4 MB file system: the disk fills up; the write error is reported at once,
// the run ends incomplete (exit 1), and no result file is left empty or cut short.
TEST(TruthfulReports, AFullDiskEndsTheRunIncompleteWithNoTruncatedResultFile) {
  const fs::path mount_point = tempDir("full_disk");
  fs::create_directories(mount_point);
  if (::mount("passid_full", mount_point.c_str(), "tmpfs", 0, "size=4m") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs CAP_SYS_ADMIN): " << std::strerror(errno);
  struct Unmount {
    fs::path p;
    ~Unmount() {
      ::umount2(p.c_str(), MNT_DETACH);
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } unmount{mount_point};
  PassidRun run(mount_point / "run", 225, {"--set", "duration=45"});
  const int code = run.wait(120.0);
  const std::string log = run.log();
  EXPECT_EQ(code, 1) << log;
  EXPECT_NE(log.find("the run folder cannot be written"), std::string::npos) << log;
  EXPECT_NE(log.find("No space left on device"), std::string::npos) << log;
  int whole = 0;
  for (const char* file : {"summary.json", "monitor.json"}) {
    const fs::path p = mount_point / "run" / file;
    if (!fs::exists(p)) continue;  // not written at all: the disk was full
    EXPECT_GT(fs::file_size(p), 0u) << p;
    EXPECT_NO_THROW(readJson(p)) << p << " is not whole";
    ++whole;
  }
  std::cout << whole << " of 2 result files written whole, the others absent\n";
}
