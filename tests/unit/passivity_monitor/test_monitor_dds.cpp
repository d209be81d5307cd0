// passid-monitor as a child process on its own DDS domain: a passive stream, then one whose
// ledger injects energy (the consistency check) while the plant receives more energy than the
// declared budget (the independent check); reports and alarms over DDS, the exit code and the
// summary file.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/BatchesPubSubTypes.h"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"
#include "synthetic_run.hpp"

extern char** environ;

namespace pd = passid::dds;
namespace pm = passid::msg;
namespace mon = passid::passivity_monitor;
using namespace std::chrono_literals;
using eprosima::fastdds::dds::SampleInfo;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

constexpr int kDomain = 113;  // this test's own domain (no other test uses it)

template <class F>
bool waitUntil(F&& f, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!f()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

// The monitor child: started in the constructor, killed in the destructor if still running.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~Child() {
    if (pid_ > 0 && terminate(5000ms) < 0 && running()) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  bool running() {
    if (exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
    }
    return !exited_;
  }
  /// SIGTERM, then the exit code within timeout (-1: killed or timed out).
  int terminate(std::chrono::milliseconds timeout) {
    if (running()) kill(pid_, SIGTERM);
    if (!waitUntil([&] { return !running(); }, timeout)) return -1;
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

struct Received {
  std::mutex m;
  std::vector<pm::PassivityReport> reports;
  std::vector<pm::Event> events;
  int count(const std::string& kind) {
    std::lock_guard<std::mutex> l(m);
    int n = 0;
    for (const auto& e : events)
      n += e.source().to_string() == "monitor" && e.kind().to_string() == kind;
    return n;
  }
  long long lastSeq() {
    std::lock_guard<std::mutex> l(m);
    return reports.empty() ? -1 : static_cast<long long>(reports.back().seq());
  }
};

// The reports, read over the transport (data sharing off), like a tool on another host would.
class ReportReader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReportReader(pd::Participant& p, Received& rx) : p_(p), rx_(rx) {
    using namespace eprosima::fastdds::dds;
    DataReaderQos qos;
    p.subscriber()->get_datareader_qos_from_profile(pd::topics::kPassivityReport, qos);
    qos.data_sharing().off();
    reader_ = p.subscriber()->create_datareader(
        p.topic<pm::PassivityReportPubSubType>(pd::topics::kPassivityReport), qos, this,
        StatusMask::data_available() << StatusMask::subscription_matched());
  }
  ~ReportReader() override {
    reader_->set_listener(nullptr);
    p_.subscriber()->delete_datareader(reader_);
  }
  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    SampleInfo info;
    while (r->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> l(rx_.m);
      rx_.reports.push_back(sample_);
    }
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    matched_ = s.current_count;
  }
  int matched() const { return matched_.load(); }

 private:
  pd::Participant& p_;
  Received& rx_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  pm::PassivityReport sample_;
  std::atomic<int> matched_{0};
};

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/monitor_dds_" + std::to_string(getpid()) + "_" + name;
}

// The project's profiles with this process's participant on loopback UDP only (no SHM port):
// the monitor child keeps the profiles as they are.
std::string udpOnlyProfiles() {
  std::ifstream in(pd::defaultProfilesFile());
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string shm = "<transport_id>passid_shm</transport_id>";
  const auto user = xml.find("<userTransports>");
  const auto at = xml.find(shm, user);
  if (user != std::string::npos && at != std::string::npos) xml.erase(at, shm.size());
  const std::string path = tempPath("profiles.xml");
  std::ofstream(path) << xml;
  return path;
}

}  // namespace

TEST(MonitorDds, FlagsTheInjectingStreamAndWritesTheSummary) {
  const std::string config = tempPath("scenario.yaml"), summary = tempPath("summary.json");
  std::ofstream(config) << "monitor:\n  tolerance: 1.0e-6\n  independent_tolerance: 0.5\n";
  std::remove(summary.c_str());

  Child child({PASSID_MONITOR_EXE, "--config", config, "--domain", std::to_string(kDomain), "--set",
               "monitor.independent_tolerance=1.0e-3", "--set", "monitor.match_window=32", "--set",
               "controller.mode=classic", "--summary", summary});
  ASSERT_TRUE(child.started());

  pd::ParticipantOptions o;
  o.name = "monitor_test";
  o.domain = kDomain;
  o.profiles_file = udpOnlyProfiles();
  pd::Participant p(o);
  Received rx;
  auto onEvent = [&](const pm::Event& e, const SampleInfo&) {
    std::lock_guard<std::mutex> l(rx.m);
    rx.events.push_back(e);
  };
  auto events = std::make_unique<pd::Reader<pm::EventPubSubType>>(p, pd::topics::kEvents,
                                                                  pd::topics::kEvents, onEvent);
  ReportReader reports(p, rx);
  // Now and then (about 1 run in 8 here) the monitor's side never matches our events reader
  // although ours matched its writer; a new reader is a new announcement: at most 3 tries.
  for (int attempt = 0; attempt < 3 && rx.count("ready") == 0 && child.running(); ++attempt) {
    if (attempt > 0)
      events = std::make_unique<pd::Reader<pm::EventPubSubType>>(p, pd::topics::kEvents,
                                                                 pd::topics::kEvents, onEvent);
    waitUntil([&] { return rx.count("ready") >= 1 || !child.running(); }, 7s);
  }
  ASSERT_TRUE(child.running());
  ASSERT_GE(rx.count("ready"), 1) << "no ready event; events writers matched " << events->matched()
                                  << ", report writers " << reports.matched();
  // the writers join once the monitor's readers exist (as the sim's do in lockstep)
  // the sim's and the controller's batches (idl/Batches.idl), 5 cycles each, the states a
  // batch ahead of the controller's cycles as in a run
  pd::Writer<pm::RobotStateBatchPubSubType> states(p, pd::topics::kRobotStateBatch,
                                                   pd::topics::kTelemetryBatchProfile);
  pd::Writer<pm::ControllerBatchPubSubType> cycles(p, pd::topics::kControllerBatch,
                                                   pd::topics::kTelemetryBatchProfile);
  ASSERT_TRUE(states.waitForReaders(1, 10s));
  ASSERT_TRUE(cycles.waitForReaders(1, 10s));
  ASSERT_TRUE(waitUntil([&] { return reports.matched() == 1; }, 10s));
  // both sides of every match: the monitor's view of our readers is not observable from here
  std::this_thread::sleep_for(1s);

  mon::testing::SyntheticRun run;
  run.dissipation = 0.5;  // W: passive
  pm::RobotState s;
  pm::JointCommand c;
  pm::TankState k;
  pm::RobotStateBatch state_batch;
  pm::ControllerBatch cycle_batch, next_cycles;
  std::uint64_t states_batched = 0, cycles_batched = 0;
  // The plant side: q integrated from qdot (semi-implicit Euler, as Bullet), the torque applied
  // over step k-1 -> k is the command of seq k-1; the energy it delivered is summed here.
  std::vector<double> q(mon::kMaxJoints, 0.0), tau_applied(mon::kMaxJoints, 0.0);
  double work = 0.0, crossed_at = -1.0;  // when work first exceeds the budget + tolerance
  auto publish = [&](std::uint64_t seq) {
    const mon::CycleInput in = run.cycle(seq);
    s.seq(seq);
    s.t(in.t);
    s.nj(static_cast<uint16_t>(in.nj));
    c.seq(seq);
    c.t(in.t);
    c.nj(static_cast<uint16_t>(in.nj));
    for (int i = 0; i < in.nj; ++i) {
      const double dq = seq > 0 ? in.qdot[i] * run.dt : 0.0;
      q[i] += dq;
      work += tau_applied[i] * dq;
      s.q()[i] = q[i];
      s.tau()[i] = tau_applied[i];
      s.v()[i] = in.qdot[i], c.tau()[i] = in.tau[i];
      tau_applied[i] = in.tau[i];
    }
    if (crossed_at < 0.0 && work > 2.9 + 1e-3) crossed_at = in.t;
    k.seq(seq);
    k.t(in.t);
    k.h(in.tank.h);
    k.energy(in.tank.energy);
    k.e_min(in.tank.e_min);
    k.e_max(in.tank.e_max);
    k.h_dot(in.tank.h_dot);
    k.port_power(in.tank.port_power);
    k.storage_initial(3.0);  // declared before the first cycle (seq 0)
    k.first_seq(0);
    state_batch.states().push_back(s);
    next_cycles.commands().push_back(c);
    if (seq != 100) next_cycles.tanks().push_back(k);  // seq 100's partner goes missing
    if (state_batch.states().size() < 5 && seq != 999) return;
    state_batch.first_index(states_batched);
    states_batched += state_batch.states().size();
    ASSERT_TRUE(states.write(state_batch));
    state_batch.states().clear();
    if (!cycle_batch.commands().empty()) {  // the controller's batch of the states before
      cycle_batch.first_index(cycles_batched);
      cycles_batched += cycle_batch.commands().size();
      ASSERT_TRUE(cycles.write(cycle_batch));
    }
    cycle_batch = next_cycles;
    next_cycles.commands().clear();
    next_cycles.tanks().clear();
    if (seq == 999) {
      cycle_batch.first_index(cycles_batched);
      ASSERT_TRUE(cycles.write(cycle_batch));
    }
  };
  auto stream = [&](std::uint64_t from, std::uint64_t to) {
    for (std::uint64_t q = from; q < to; ++q) {
      publish(q);
      std::this_thread::sleep_for(1ms);
      if (q % 5 == 4) {  // flow control: the reports lag by the window (32) and a batch at most
        ASSERT_TRUE(waitUntil([&] { return rx.lastSeq() + 50 >= static_cast<long long>(q); }, 10s))
            << "reports stalled at " << rx.lastSeq() << ", published " << q
            << ", report writers matched " << reports.matched() << ", monitor running "
            << child.running() << ", readers " << states.matched() << cycles.matched();
      }
    }
  };
  stream(0, 500);
  ASSERT_TRUE(waitUntil([&] { return rx.lastSeq() >= 490; }, 10s)) << rx.lastSeq();
  EXPECT_EQ(rx.count("passivity_alarm"), 0);
  {
    std::lock_guard<std::mutex> l(rx.m);
    const pm::PassivityReport& r = rx.reports.back();
    EXPECT_EQ(r.consistency_violations(), 0u);
    EXPECT_EQ(r.independent_violations(), 0u);
    EXPECT_EQ(r.balance_violations(), 0u);
    EXPECT_EQ(r.tank_violations(), 0u);
    EXPECT_TRUE(r.tank_in_bounds());
    EXPECT_NEAR(r.independent_budget(), 2.9, 1e-12);
    EXPECT_GT(r.independent_margin(), 0.0);
    if (r.unchecked_time() == 0.0) {  // no state lost (a loaded machine may drop some)
      EXPECT_NEAR(r.independent_margin(), 2.9 - r.independent_work(), 1e-12);
    }
    EXPECT_GE(rx.reports.size(), 40u);  // ~100 Hz of sim time over 0.49 s
    EXPECT_LE(rx.reports.size(), 60u);
  }

  std::uint64_t lost = 0, violations = 0, independent = 0;
  run.dissipation = 0.0;
  run.injection = 2.0;  // W: the ledger is non-passive from seq 500 on (consistency)
  run.drive = 300.0;    // W into the plant: the budget is spent within ~0.3 s (independent)
  stream(500, 1000);
  ASSERT_TRUE(waitUntil([&] { return rx.lastSeq() >= 999; }, 10s)) << rx.lastSeq();
  ASSERT_TRUE(waitUntil([&] { return rx.count("passivity_alarm") >= 2; }, 5s));
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(rx.count("passivity_alarm"), 2);  // one per check and second of sim time
  {
    std::lock_guard<std::mutex> l(rx.m);
    bool saw_consistency = false, saw_independent = false;
    for (const auto& e : rx.events) {
      if (e.kind().to_string() != "passivity_alarm") continue;
      const std::string text = e.text().to_string();
      if (text.find("consistency check") != std::string::npos) {
        saw_consistency = true;
        EXPECT_NEAR(e.t(), 0.5, 1e-9);
        EXPECT_NE(text.find("rate (eq. 34)"), std::string::npos) << text;
      }
      if (text.find("independent check") != std::string::npos) {
        saw_independent = true;
        // the declared storage stops explaining the delivered energy (the balance) before
        // the budget is spent (the bound, at crossed_at)
        EXPECT_GT(e.t(), 0.5) << text;
        EXPECT_LE(e.t(), crossed_at + 1e-9) << text;
        EXPECT_NE(text.find("delivered"), std::string::npos) << text;
      }
    }
    EXPECT_TRUE(saw_consistency);
    EXPECT_TRUE(saw_independent);
    const pm::PassivityReport& r = rx.reports.back();
    EXPECT_EQ(r.seq(), 999u);
    lost = 1000 - r.samples();                    // seq 100, plus what a loaded machine may drop
    EXPECT_LE(r.consistency_violations(), 500u);  // every injecting cycle that arrived
    EXPECT_GE(r.consistency_violations() + lost, 501u);
    EXPECT_GT(r.independent_violations(), 100u);
    EXPECT_GT(r.balance_violations(), 100u);
    EXPECT_LT(r.independent_margin(), -10.0);  // tens of J delivered against 2.9 J
    if (r.unchecked_time() == 0.0) {
      EXPECT_NEAR(r.independent_work(), work, 1e-9);
    }
    violations = r.consistency_violations();
    independent = r.independent_violations();
  }

  EXPECT_EQ(child.terminate(15s), 0);
  std::ifstream in(summary);
  ASSERT_TRUE(in.good()) << summary;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("consistency_samples").get<std::uint64_t>(), 1000 - lost);
  EXPECT_GE(j.at("missing_samples").get<std::uint64_t>(), 1u);  // seq 100's tank state
  EXPECT_LE(j.at("missing_samples").get<std::uint64_t>(), lost);
  EXPECT_EQ(j.at("consistency_violations").get<std::uint64_t>(), violations);
  EXPECT_EQ(j.at("tank_violations").get<int>(), 0);
  EXPECT_NEAR(j.at("worst_rate_excess").get<double>(), 2.0, 1e-9);
  EXPECT_GE(j.at("independent_violations").get<std::uint64_t>(), independent);
  EXPECT_LT(j.at("independent_margin_min").get<double>(), -10.0);
  EXPECT_TRUE(j.at("independent_declared").get<bool>());
  if (j.at("unchecked_time").get<double>() == 0.0) {
    EXPECT_EQ(j.at("independent_checked").get<std::uint64_t>(), 999u);
    EXPECT_NEAR(j.at("independent_work").get<double>(), work, 1e-9);
  }
  std::remove(config.c_str());
  std::remove(summary.c_str());
  std::remove(o.profiles_file.c_str());
}

TEST(MonitorDds, BadConfigValueExitsOneNamingTheField) {
  const std::string config = tempPath("bad.yaml");
  std::ofstream(config) << "monitor:\n  tolerance: -3\n";
  Child child({PASSID_MONITOR_EXE, "--config", config, "--domain", std::to_string(kDomain)});
  ASSERT_TRUE(child.started());
  EXPECT_TRUE(waitUntil([&] { return !child.running(); }, 15s));
  EXPECT_EQ(child.terminate(1s), 1);
  std::remove(config.c_str());
}
