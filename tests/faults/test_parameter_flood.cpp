// Issue #20, a buggy or hostile peer on the parameter service: planner + controller + sim in
// lockstep over DDS (domain 195). 1,100 ParameterRequests for unknown names each get exactly one
// rejection and leave no parameter_event entry, so `passid param get/list` still work; a burst of
// 200 valid requests in 2 s gets 200 verdicts, one per request_id; `passid param set` with text
// for a number (or a number for a text parameter) names the parameter and the value, exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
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
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ParametersPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace pd = passid::dds;
namespace pm = passid::msg;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kScenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
const std::string kServices = PASSID_SERVICES_DIR;
constexpr int kDomain = 195;

std::vector<std::string> serviceArgs(const std::string& exe) {
  return passid::itest::serviceArgs(exe, kScenario, kDomain);
}

/// build/services/passid with `args` (and --domain), its output captured.
passid::itest::Captured runCli(const std::string& args) {
  // generous: a loaded machine discovers slowly
  return passid::itest::runCaptured(kServices + "/passid " + args + " --domain " +
                                    std::to_string(kDomain) + " --timeout 20");
}

/// What this process hears from the controller.
struct Heard {
  std::mutex m;
  std::map<unsigned, std::vector<pm::ParameterVerdict>> verdicts;  // by request_id
  std::map<std::string, pm::ParameterEvent> parameters;            // latest per name
  std::set<unsigned> event_ids;  // request_ids seen on parameter_event
  double t = 0.0;                // latest sim time of tank_state
};

/// The three services and this process's endpoints, shared by the tests of the suite.
class ParameterFlood : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    logs_ = ::testing::TempDir() + "/passid_parameter_flood_";
    for (const char* who : {"planner", "controller", "sim"})
      std::ofstream(logs_ + who + ".log", std::ios::trunc);
    heard_ = std::make_unique<Heard>();
    participant_ = std::make_unique<pd::Participant>(
        pd::ParticipantOptions{.name = "test_parameter_flood", .domain = kDomain});
    Heard& h = *heard_;
    events_ = std::make_unique<pd::Reader<pm::ParameterEventPubSubType>>(
        *participant_, pd::topics::kParameterEvent, pd::topics::kParameterEvent,
        [&h](const pm::ParameterEvent& e, const eprosima::fastdds::dds::SampleInfo&) {
          if (e.component_name().to_string() != "controller") return;
          std::lock_guard<std::mutex> l(h.m);
          h.parameters[e.name().to_string()] = e;
          if (e.request_id() != 0) h.event_ids.insert(e.request_id());
        });
    verdicts_ = std::make_unique<pd::Reader<pm::ParameterVerdictPubSubType>>(
        *participant_, pd::topics::kParameterVerdict, pd::topics::kParameterVerdict,
        [&h](const pm::ParameterVerdict& v, const eprosima::fastdds::dds::SampleInfo&) {
          if (v.component_name().to_string() != "controller") return;
          std::lock_guard<std::mutex> l(h.m);
          h.verdicts[v.request_id()].push_back(v);
        });
    tank_ = std::make_unique<pd::Reader<pm::TankStatePubSubType>>(
        *participant_, pd::topics::kTankState, pd::topics::kTelemetryRecorderProfile,
        [&h](const pm::TankState& k, const eprosima::fastdds::dds::SampleInfo&) {
          std::lock_guard<std::mutex> l(h.m);
          h.t = std::max(h.t, k.t());
        });
    requests_ = std::make_unique<pd::Writer<pm::ParameterRequestPubSubType>>(
        *participant_, pd::topics::kParameterRequest, pd::topics::kParameterRequest);
    ready_ = std::make_unique<pd::Writer<pm::EventPubSubType>>(*participant_, pd::topics::kEvents,
                                                               pd::topics::kEvents);
    planner_ = std::make_unique<passid::cli::ChildProcess>("planner", serviceArgs("passid-planner"),
                                                           logs_ + "planner.log");
    controller_ = std::make_unique<passid::cli::ChildProcess>(
        "controller", serviceArgs("passid-controller"), logs_ + "controller.log");
    auto sim_args = serviceArgs("passid-sim");
    // long enough for every test of the suite; TearDownTestSuite stops it
    sim_args.insert(sim_args.end(), {"--mode", "lockstep", "--duration", "600", "--wait-for",
                                     "controller,planner,test"});
    sim_ = std::make_unique<passid::cli::ChildProcess>("sim", sim_args, logs_ + "sim.log");

    setup_error_.clear();
    if (!requests_->waitForReaders(1, 60s) || !verdicts_->waitForWriters(1, 60s) ||
        !tank_->waitForWriters(1, 60s)) {
      setup_error_ = "the controller's endpoints did not match\n" + tail("controller");
      return;
    }
    const auto end = Clock::now() + 30s;
    while (parameter("tasks.com.kd").values().empty() && Clock::now() < end)
      std::this_thread::sleep_for(20ms);
    if (parameter("tasks.com.kd").values().empty()) {
      setup_error_ = "no tasks.com.kd on parameter_event\n" + tail("controller");
      return;
    }
    std::this_thread::sleep_for(300ms);
    pm::Event r;
    r.source("test");
    r.kind("ready");
    ready_->write(r);
    const auto t_end = Clock::now() + 60s;
    while (simTime() < 0.2 && Clock::now() < t_end) std::this_thread::sleep_for(10ms);
    if (simTime() < 0.2) setup_error_ = "the loop did not start\n" + tail("sim");
  }

  static void TearDownTestSuite() {
    if (sim_) sim_->stop(5s);
    if (controller_) controller_->stop(5s);
    if (planner_) planner_->stop(5s);
    sim_.reset();
    controller_.reset();
    planner_.reset();
    requests_.reset();
    ready_.reset();
    events_.reset();
    verdicts_.reset();
    tank_.reset();
    participant_.reset();
    heard_.reset();
  }

  void SetUp() override {
    ASSERT_TRUE(setup_error_.empty()) << setup_error_;
    ASSERT_TRUE(controller_->running()) << tail("controller");
  }

  static std::string tail(const std::string& who) {
    return passid::cli::fileTail(logs_ + who + ".log", 25);
  }
  static double simTime() {
    std::lock_guard<std::mutex> l(heard_->m);
    return heard_->t;
  }
  static pm::ParameterEvent parameter(const std::string& name) {
    std::lock_guard<std::mutex> l(heard_->m);
    const auto it = heard_->parameters.find(name);
    return it == heard_->parameters.end() ? pm::ParameterEvent() : it->second;
  }
  static bool send(unsigned id, const std::string& name, const std::vector<double>& values) {
    pm::ParameterRequest q;
    q.request_id(id);
    q.requester("test_parameter_flood");
    q.component_name("controller");
    q.name(name);
    q.values(values);
    return requests_->write(q);
  }
  /// Waits (at most `timeout`) until every id in [first, last] has a verdict; how many have.
  static int waitForVerdicts(unsigned first, unsigned last, std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    int have = 0;
    for (;;) {
      have = 0;
      {
        std::lock_guard<std::mutex> l(heard_->m);
        for (unsigned id = first; id <= last; ++id) have += heard_->verdicts.count(id) ? 1 : 0;
      }
      if (have == static_cast<int>(last - first + 1) || Clock::now() >= end) return have;
      std::this_thread::sleep_for(20ms);
    }
  }

  static inline std::string logs_, setup_error_;
  static inline std::unique_ptr<Heard> heard_;
  static inline std::unique_ptr<pd::Participant> participant_;
  static inline std::unique_ptr<pd::Reader<pm::ParameterEventPubSubType>> events_;
  static inline std::unique_ptr<pd::Reader<pm::ParameterVerdictPubSubType>> verdicts_;
  static inline std::unique_ptr<pd::Reader<pm::TankStatePubSubType>> tank_;
  static inline std::unique_ptr<pd::Writer<pm::ParameterRequestPubSubType>> requests_;
  static inline std::unique_ptr<pd::Writer<pm::EventPubSubType>> ready_;
  static inline std::unique_ptr<passid::cli::ChildProcess> planner_, controller_, sim_;
};

}  // namespace

TEST_F(ParameterFlood, UnknownNamesAreAnsweredOnceAndLeaveNoTrace) {
  constexpr unsigned kFirst = 1000, kCount = 1100;
  std::size_t declared = 0;
  {
    std::lock_guard<std::mutex> l(heard_->m);
    declared = heard_->parameters.size();
  }
  const auto t0 = Clock::now();
  int write_failures = 0;
  for (unsigned i = 0; i < kCount; ++i) {
    if (!send(kFirst + i, "junk.flood_" + std::to_string(i), {1.0})) ++write_failures;
    std::this_thread::sleep_for(1ms);  // about 1,000 requests/s
  }
  EXPECT_EQ(write_failures, 0);
  const int answered = waitForVerdicts(kFirst, kFirst + kCount - 1, 30s);
  std::cout << kCount << " unknown-name requests sent in "
            << std::chrono::duration<double>(Clock::now() - t0).count() << " s, " << answered
            << " answered\n";
  EXPECT_EQ(answered, static_cast<int>(kCount));
  {
    std::lock_guard<std::mutex> l(heard_->m);
    for (unsigned i = 0; i < kCount; ++i) {
      const auto it = heard_->verdicts.find(kFirst + i);
      if (it == heard_->verdicts.end()) continue;
      ASSERT_EQ(it->second.size(), 1u) << "request " << kFirst + i << " answered twice";
      const pm::ParameterVerdict& v = it->second.front();
      EXPECT_EQ(v.kind(), pm::PARAM_REJECTED);
      EXPECT_EQ(v.requester().to_string(), "test_parameter_flood");
      EXPECT_EQ(v.name().to_string(), "junk.flood_" + std::to_string(i));
      EXPECT_EQ(v.reason().to_string(),
                "unknown parameter 'junk.flood_" + std::to_string(i) + "' of controller");
    }
    // parameter_event still holds the declared names only
    for (const auto& [name, e] : heard_->parameters)
      EXPECT_EQ(name.rfind("junk.", 0), std::string::npos) << name << " is on parameter_event";
    EXPECT_EQ(heard_->parameters.size(), declared);
  }

  const passid::itest::Captured get = runCli("param get controller tasks.com.kd");
  EXPECT_EQ(get.code, 0) << get.output;
  EXPECT_NE(get.output.find("tasks.com.kd = ["), std::string::npos) << get.output;
  const passid::itest::Captured list = runCli("param list controller");
  EXPECT_EQ(list.code, 0) << list.output;
  EXPECT_EQ(list.output.find("junk"), std::string::npos) << list.output;
  int lines = 0;
  for (char c : list.output) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, static_cast<int>(declared)) << list.output;
  std::cout << "after the flood: param get exit " << get.code << ", param list " << lines
            << " parameters (" << declared << " declared)\n";
}

TEST_F(ParameterFlood, BurstOfValidRequestsGetsOneVerdictEach) {
  constexpr unsigned kFirst = 5000, kCount = 200;
  const std::vector<double> kd = parameter("tasks.com.kd").values();
  ASSERT_EQ(kd.size(), 3u);
  const auto t0 = Clock::now();
  int write_failures = 0;
  for (unsigned i = 0; i < kCount; ++i) {
    std::vector<double> v = kd;
    v[0] += (i % 2) * 0.01;  // small valid changes, and back
    if (!send(kFirst + i, "tasks.com.kd", v)) ++write_failures;
    std::this_thread::sleep_until(t0 + (i + 1) * 10ms);  // 200 in 2 s
  }
  const double burst_s = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_EQ(write_failures, 0);
  EXPECT_LT(burst_s, 2.5);
  const int answered = waitForVerdicts(kFirst, kFirst + kCount - 1, 60s);
  EXPECT_EQ(answered, static_cast<int>(kCount));
  std::map<std::string, int> reasons;
  int accepted = 0, on_events = 0;
  {
    std::lock_guard<std::mutex> l(heard_->m);
    for (unsigned id = kFirst; id < kFirst + kCount; ++id) {
      const auto it = heard_->verdicts.find(id);
      if (it == heard_->verdicts.end()) continue;
      EXPECT_EQ(it->second.size(), 1u) << "request " << id;
      const pm::ParameterVerdict& v = it->second.front();
      EXPECT_EQ(v.name().to_string(), "tasks.com.kd");
      if (v.kind() == pm::PARAM_ACCEPTED) ++accepted;
      std::string r = v.reason().to_string();
      reasons[(v.kind() == pm::PARAM_ACCEPTED ? "accepted: " : "rejected: ") +
              r.substr(0, r.find_first_of("0123456789"))]++;
      on_events += heard_->event_ids.count(id) ? 1 : 0;
    }
  }
  std::cout << kCount << " requests in " << burst_s << " s: " << answered << " verdicts, "
            << accepted << " accepted; " << on_events
            << " of them also seen on parameter_event (keep-last 1 per name)\n";
  for (const auto& [r, n] : reasons) std::cout << "  " << n << " x " << r << "\n";

  // the same 200 back to back (no pacing): many requests per cycle, verdicts for one name in a
  // row (before: 195 of 200 answered on parameter_event)
  constexpr unsigned kSecond = 6000;
  for (unsigned i = 0; i < kCount; ++i) {
    std::vector<double> v = kd;
    v[0] += (i % 2) * 0.01;
    EXPECT_TRUE(send(kSecond + i, "tasks.com.kd", v)) << i;
  }
  const int answered_b2b = waitForVerdicts(kSecond, kSecond + kCount - 1, 60s);
  EXPECT_EQ(answered_b2b, static_cast<int>(kCount));
  int twice = 0, on_events_b2b = 0;
  {
    std::lock_guard<std::mutex> l(heard_->m);
    for (unsigned id = kSecond; id < kSecond + kCount; ++id) {
      const auto it = heard_->verdicts.find(id);
      if (it != heard_->verdicts.end() && it->second.size() != 1) ++twice;
      on_events_b2b += heard_->event_ids.count(id) ? 1 : 0;
    }
  }
  EXPECT_EQ(twice, 0);
  std::cout << kCount << " requests back to back: " << answered_b2b << " verdicts; "
            << on_events_b2b << " also seen on parameter_event\n";
}

TEST_F(ParameterFlood, CliNamesTextGivenForANumberAndANumberGivenForText) {
  const passid::itest::Captured text = runCli("param set controller tasks.com.kd abc");
  EXPECT_EQ(text.code, 2) << text.output;
  EXPECT_NE(text.output.find(
                "tasks.com.kd: 'abc' is not a number (expects 3 numbers, or 1 for all, 1/s)"),
            std::string::npos)
      << text.output;
  const passid::itest::Captured mixed = runCli("param set controller tasks.com.kd 5 x 5");
  EXPECT_EQ(mixed.code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("tasks.com.kd: 'x' is not a number"), std::string::npos)
      << mixed.output;
  const passid::itest::Captured number = runCli("param set controller mode 5");
  EXPECT_EQ(number.code, 2) << number.output;
  EXPECT_NE(number.output.find("mode: '5' is a number; it takes a word (now 'passive')"),
            std::string::npos)
      << number.output;
  EXPECT_EQ(parameter("mode").text().to_string(), "passive");
  // a well-formed request still gets its verdict through the CLI
  const passid::itest::Captured ok = runCli("param set controller gains.ramp_margin 0.2");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("accepted: controller gains.ramp_margin = [0.2]"), std::string::npos)
      << ok.output;
  std::cout << text.output << mixed.output << number.output << ok.output;
}
