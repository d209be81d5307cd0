// `passid param|echo|run` as child processes against real DDS peers in this test (loopback only).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "passid/cli/child_process.hpp"
#include "passid/dds/parameter_server.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid_msgs/EventsPubSubTypes.h"

namespace pc = passid::cli;
namespace pd = passid::dds;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

struct Result {
  int code = -1;
  std::string output;  ///< stdout and stderr
};

/// Runs `exe` with `args`, at most `timeout` (then killed: the test fails).
Result runProgram(const std::string& exe, const std::vector<std::string>& args,
                  std::chrono::seconds timeout = 30s) {
  static int counter = 0;
  const fs::path log = fs::temp_directory_path() / ("passid_cli_run_" + std::to_string(::getpid()) +
                                                    "_" + std::to_string(++counter) + ".log");
  std::vector<std::string> argv{exe};
  argv.insert(argv.end(), args.begin(), args.end());
  Result r;
  {
    pc::ChildProcess child(fs::path(exe).filename().string(), argv, log.string());
    if (!child.waitFor(timeout)) {
      child.stop(2s);
      ADD_FAILURE() << exe << " did not finish within " << timeout.count() << " s";
    }
    r.code = child.exitCode();
  }
  std::ifstream f(log);
  std::stringstream ss;
  ss << f.rdbuf();
  r.output = ss.str();
  fs::remove(log);
  return r;
}

/// The first of `exes` not built in PASSID_SERVICES_DIR ("" when all are).
std::string missingService(std::initializer_list<const char*> exes) {
  for (const char* exe : exes)
    if (!fs::exists(fs::path(PASSID_SERVICES_DIR) / exe)) return exe;
  return {};
}

/// Runs the passid CLI with `args`, at most `timeout`.
Result runCli(const std::vector<std::string>& args, std::chrono::seconds timeout = 30s) {
  return runProgram(PASSID_CLI, args, timeout);
}

fs::path tempFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

/// A component's parameter server on its own domain, applying requests between "cycles"; with
/// a security directory, as the controller identity.
class FakeComponent {
 public:
  explicit FakeComponent(int domain, const std::string& security_dir = "")
      : participant_(options(domain, security_dir)), params_(participant_, "controller") {
    pd::ParameterSpec spec;
    spec.name = "tasks.com.kp";
    spec.size = 3;
    spec.min_value = 0.0;
    spec.max_value = 1e4;
    spec.unit = "1/s^2";
    spec.doc = "CoM task stiffness";
    params_.declare(
        spec,
        [this](const std::vector<double>& v, const std::string&, std::string&) {
          std::lock_guard<std::mutex> l(mutex_);
          kp_ = v;
          return std::string();
        },
        [this] {
          std::lock_guard<std::mutex> l(mutex_);
          return kp_;
        });
    params_.start();
    params_.setActive(true);
    loop_ = std::thread([this] {
      double t = 0.0;
      while (!stop_) {
        params_.applyPending(t += 0.001);
        std::this_thread::sleep_for(2ms);
      }
    });
  }
  ~FakeComponent() {
    stop_ = true;
    loop_.join();
  }
  std::vector<double> kp() {
    std::lock_guard<std::mutex> l(mutex_);
    return kp_;
  }

 private:
  static pd::ParticipantOptions options(int domain, const std::string& security_dir) {
    pd::ParticipantOptions o;
    o.name = "fake_controller";
    o.domain = domain;
    o.security_dir = security_dir;
    o.identity = "controller";
    return o;
  }
  pd::Participant participant_;
  pd::ParameterServer params_;
  std::mutex mutex_;
  std::vector<double> kp_{50.0, 50.0, 50.0};
  std::atomic<bool> stop_{false};
  std::thread loop_;
};

}  // namespace

TEST(PassidRun, MissingScenarioExitsTwoNamingTheFile) {
  const Result r = runCli({"run", "/nonexistent/no_scenario.yaml", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/no_scenario.yaml"), std::string::npos) << r.output;
}

TEST(PassidRun, MalformedScenarioOrOverrideExitsTwo) {
  const fs::path bad = tempFile("malformed.yaml", "name: [unclosed\nduration: 3\n");
  Result r = runCli({"run", bad.string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string()), std::string::npos) << r.output;
  fs::remove(bad);
  const std::string scenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  r = runCli({"run", scenario, "--set", "no_such_section.key=1", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no_such_section"), std::string::npos) << r.output;
  r = runCli({"run", scenario, "--set", "duration", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output;
  // a key of the plant file it references: checked before any service starts
  r = runCli({"run", scenario, "--set", "sim.world.grund.friction=0.6", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("talos_plant.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("world.grund"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(") -> "), std::string::npos) << r.output;  // no run started
}

// --mode realtime: the sim's 1 kHz clock does not wait for the controller. The run says how late
// it was: the steps taken without the command for their state (late_commands, of timed_cycles,
// one per plant step) and the state-to-command latency the sim measured; printed by passid run.
TEST(PassidRun, RealtimeRunReportsHowLateItWas) {
  const fs::path out =
      fs::temp_directory_path() / ("passid_cli_run_realtime_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string scenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  // with the loop's processes at SCHED_FIFO 20 and pinned (services/README.md): each says
  // what it applied, or that it was not permitted
  const Result r =
      runCli({"run", scenario, "--mode", "realtime", "--set", "duration=3.0", "--out", out.string(),
              "--domain", "124", "--stall-timeout", "30", "--rt-priority", "20", "--pin"},
             180s);
  EXPECT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "summary.json")) << r.output;
  std::ifstream f(out / "summary.json");
  const auto summary = nlohmann::json::parse(f);
  ASSERT_TRUE(summary["late_commands"].is_number()) << summary.dump(1);
  const long long cycles = summary["timed_cycles"].get<long long>();
  EXPECT_NEAR(static_cast<double>(cycles), 3000.0, 2.0);  // one per plant step
  const long long late = summary["late_commands"].get<long long>();
  EXPECT_GE(late, 0);
  EXPECT_LE(late, cycles);
  EXPECT_GT(summary["state_to_command_p50_us"].get<double>(), 0.0);
  EXPECT_GE(summary["state_to_command_p99_us"].get<double>(),
            summary["state_to_command_p50_us"].get<double>());
  EXPECT_NE(
      r.output.find("late commands " + std::to_string(late) + " of " + std::to_string(cycles)),
      std::string::npos)
      << r.output;
  for (const char* service : {"sim", "controller"}) {
    std::ifstream log(out / "logs" / (std::string(service) + ".log"));
    std::stringstream text;
    text << log.rdbuf();
    EXPECT_NE(
        text.str().find(std::string("passid-") + service + ": scheduling: SCHED_FIFO priority 20"),
        std::string::npos)
        << service << ".log:\n"
        << text.str().substr(0, 400);
    EXPECT_NE(text.str().find(std::string(", CPUs ") + (std::string(service) == "sim" ? "0" : "")),
              std::string::npos)
        << text.str().substr(0, 400);
  }
  std::cout << "realtime: " << late << " late of " << cycles << ", state to command median "
            << summary["state_to_command_p50_us"] << " us, p99 "
            << summary["state_to_command_p99_us"] << " us\n";
  fs::remove_all(out);
}

// A CPU the machine lacks stops a service with its name and the machine's count (exit 2).
TEST(PassidServices, ACpuTheMachineLacksIsNamed) {
  const std::string sim = std::string(PASSID_SERVICES_DIR) + "/passid-sim";
  const std::string log =
      (fs::temp_directory_path() / ("passid_cpus_" + std::to_string(::getpid()))).string();
  const std::string cmd = sim + " --config " + PASSID_CONFIG_DIR +
                          "/scenarios/force_contact.yaml --cpus 0,999 > " + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("--cpus: CPU 999 does not exist"), std::string::npos) << text.str();
  fs::remove(log);
}

TEST(PassidParam, SetIsAcceptedOrRejectedByTheComponent) {
  constexpr int kDomain = 122;
  FakeComponent component(kDomain);
  const std::string domain = std::to_string(kDomain);
  Result r = runCli({"param", "set", "controller", "tasks.com.kp", "60", "61", "62", "--domain",
                     domain, "--timeout", "10"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("accepted"), std::string::npos) << r.output;
  EXPECT_EQ(component.kp(), (std::vector<double>{60.0, 61.0, 62.0}));

  r = runCli({"param", "set", "controller", "tasks.com.kp", "1", "2", "--domain", domain,
              "--timeout", "10"});
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("rejected"), std::string::npos) << r.output;
  r = runCli({"param", "set", "controller", "tasks.com.kp", "nan", "1", "1", "--domain", domain,
              "--timeout", "10"});
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("not finite"), std::string::npos) << r.output;
  r = runCli({"param", "set", "controller", "no.such", "1", "--domain", domain, "--timeout", "10"});
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("unknown"), std::string::npos) << r.output;
  EXPECT_EQ(component.kp(), (std::vector<double>{60.0, 61.0, 62.0}));  // old value kept

  r = runCli({"param", "get", "controller", "tasks.com.kp", "--domain", domain, "--timeout", "10"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("[60, 61, 62]"), std::string::npos) << r.output;
  r = runCli({"param", "list", "controller", "--domain", domain, "--timeout", "10"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tasks.com.kp"), std::string::npos) << r.output;

  // nobody answers for another component
  r = runCli({"param", "set", "planner", "x", "1", "--domain", domain, "--timeout", "1"});
  EXPECT_EQ(r.code, 4) << r.output;
}

TEST(PassidEcho, PrintsEventsAsJsonLines) {
  pd::ParticipantOptions o;
  o.name = "echo_test";
  o.domain = 124;
  pd::Participant p(o);
  pd::Writer<passid::msg::EventPubSubType> events(p, pd::topics::kEvents, pd::topics::kEvents);
  passid::msg::Event e;  // transient-local: the late echo reads it
  e.t(1.5);
  e.source("sim");
  e.kind("body_removed");
  e.text("block");
  ASSERT_TRUE(events.write(e));
  const Result r = runCli({"echo", "events", "--count", "1", "--domain", "124", "--timeout", "10"});
  EXPECT_EQ(r.code, 0) << r.output;
  const auto line = nlohmann::json::parse(r.output.substr(0, r.output.find('\n')));
  EXPECT_EQ(line["kind"], "body_removed");
  EXPECT_EQ(line["t"], 1.5);
}

TEST(PassidTopics, ListsTheTopicTable) {
  const Result r = runCli({"topics"});
  EXPECT_EQ(r.code, 0);
  for (const char* name : {"robot_state", "talos/joint_command", "telemetry_recorder",
                           "passid::msg::PassivityReport", "parameter_event"})
    EXPECT_NE(r.output.find(name), std::string::npos) << name;
}

// A short lockstep run over the real services (completed by the lead once they exist).
TEST(PassidRun, ShortLockstepRunWritesTheRunFolder) {
  if (const std::string m =
          missingService({"passid-sim", "passid-controller", "passid-monitor", "passid-planner"});
      !m.empty())
    GTEST_SKIP() << m << " is not built in " << PASSID_SERVICES_DIR;
  const fs::path out =
      fs::temp_directory_path() / ("passid_cli_run_smoke_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string scenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  const Result r = runCli({"run", scenario, "--set", "duration=2.0", "--out", out.string(),
                           "--domain", "123", "--quiet", "--stall-timeout", "30"},
                          180s);
  EXPECT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "summary.json")) << r.output;
  std::ifstream f(out / "summary.json");
  const auto summary = nlohmann::json::parse(f);
  EXPECT_EQ(summary["end_reason"], "scenario_end");
  EXPECT_EQ(summary["fell"], false);
  EXPECT_EQ(summary["dropped_samples"], 0);
  EXPECT_TRUE(summary["commands_per_state"]["ok"].get<bool>());
  // lockstep: the sim never steps a state without its command; it timed every step's wait
  EXPECT_EQ(summary["late_commands"], 0);
  EXPECT_EQ(summary["rejected_commands"], 0);  // the controller's commands are all valid (#20)
  EXPECT_EQ(summary["timed_cycles"], summary["commands_per_state"]["states"]);
  EXPECT_GT(summary["state_to_command_p50_us"].get<double>(), 0.0);
  EXPECT_GE(summary["state_to_command_p99_us"].get<double>(),
            summary["state_to_command_p50_us"].get<double>());
  for (const char* topic : {"robot_state", "joint_command", "tank_state", "controller_status",
                            "passivity_report", "events"})
    EXPECT_TRUE(fs::exists(out / "topics" / (std::string(topic) + ".csv"))) << topic;
  for (const char* log : {"sim", "controller", "monitor", "planner"})
    EXPECT_TRUE(fs::exists(out / "logs" / (std::string(log) + ".log"))) << log;
  fs::remove_all(out);
}

// --composed: the four components in one passid-container process. The recorder (passid run's
// own participant, another process) records every topic as in the multi-process mode, and the
// lockstep trajectory is the same as the multi-process run's to the last digit of the CSV; a
// real-time composed run ends on its scenario too.
TEST(PassidRun, ComposedLockstepRunMatchesTheMultiProcessRun) {
  if (const std::string m = missingService({"passid-sim", "passid-controller", "passid-monitor",
                                            "passid-planner", "passid-container"});
      !m.empty())
    GTEST_SKIP() << m << " is not built in " << PASSID_SERVICES_DIR;
  const fs::path base =
      fs::temp_directory_path() / ("passid_cli_run_composed_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const std::string scenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  auto run = [&](const std::string& name, bool composed, const std::string& domain) {
    std::vector<std::string> args{
        "run",      scenario, "--set",   "duration=1.5",    "--out", (base / name).string(),
        "--domain", domain,   "--quiet", "--stall-timeout", "30"};
    if (composed) args.push_back("--composed");
    const Result r = runCli(args, 180s);
    EXPECT_EQ(r.code, 0) << r.output;
    std::ifstream f(base / name / "summary.json");
    return nlohmann::json::parse(f);
  };
  const auto composed = run("composed", true, "126");
  const auto processes = run("processes", false, "127");
  for (const auto* summary : {&composed, &processes}) {
    EXPECT_EQ((*summary)["end_reason"], "scenario_end");
    EXPECT_EQ((*summary)["dropped_samples"], 0);
    EXPECT_TRUE((*summary)["commands_per_state"]["ok"].get<bool>());
    EXPECT_EQ((*summary)["late_commands"], 0);
  }
  EXPECT_EQ(composed["commands_per_state"]["states"], processes["commands_per_state"]["states"]);
  // one process: one log; every topic recorded by the external recorder
  EXPECT_TRUE(fs::exists(base / "composed" / "logs" / "container.log"));
  EXPECT_FALSE(fs::exists(base / "composed" / "logs" / "sim.log"));
  auto lastLine = [](const fs::path& file) {
    std::ifstream f(file);
    std::string line, last;
    while (std::getline(f, line))
      if (!line.empty()) last = line;
    return last;
  };
  for (const char* topic : {"robot_state", "joint_command", "tank_state", "controller_status",
                            "passivity_report", "events"})
    EXPECT_TRUE(fs::exists(base / "composed" / "topics" / (std::string(topic) + ".csv"))) << topic;
  for (const char* topic : {"robot_state", "joint_command", "tank_state"}) {
    const std::string a = lastLine(base / "composed" / "topics" / (std::string(topic) + ".csv"));
    EXPECT_FALSE(a.empty()) << topic;
    EXPECT_EQ(a, lastLine(base / "processes" / "topics" / (std::string(topic) + ".csv"))) << topic;
  }
  // and on the wall clock: the composed plant runs its 1 kHz loop and reports how late it was
  const Result rt =
      runCli({"run", scenario, "--composed", "--mode", "realtime", "--set", "duration=1.5", "--out",
              (base / "realtime").string(), "--domain", "126", "--quiet"},
             120s);
  EXPECT_EQ(rt.code, 0) << rt.output;
  std::ifstream rf(base / "realtime" / "summary.json");
  const auto realtime = nlohmann::json::parse(rf);
  EXPECT_EQ(realtime["end_reason"], "scenario_end");
  EXPECT_EQ(realtime["fell"], false);
  EXPECT_EQ(realtime["timed_cycles"], 1500);
  EXPECT_LT(realtime["late_commands"].get<long>(), 150) << realtime.dump(1);
  fs::remove_all(base);
}

// DDS-Security on (`passid security init`): a lockstep run whose participants are all
// authenticated, access-controlled and encrypted ends on its scenario with nothing lost; the
// operator identity sets a gain, the observer's request is refused before it is sent, and a
// tool without security reaches no secured component.
TEST(PassidSecurity, SecuredRunEndsOnItsScenarioAndOnlyTheOperatorSetsGains) {
  if (const std::string m =
          missingService({"passid-sim", "passid-controller", "passid-monitor", "passid-planner"});
      !m.empty())
    GTEST_SKIP() << m << " is not built in " << PASSID_SERVICES_DIR;
  const fs::path base =
      fs::temp_directory_path() / ("passid_cli_security_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const std::string dir = (base / "security").string();
  Result r = runCli({"security", "init", dir}, 120s);
  ASSERT_EQ(r.code, 0) << r.output;
  r = runCli({"security", "init", dir});
  EXPECT_EQ(r.code, 2) << r.output;  // holds files: only with --force
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  // --days: the certificates expire after 5 days, not after 6 (openssl's own reading)
  const std::string short_lived = (base / "short").string();
  r = runCli({"security", "init", short_lived, "--days", "5"}, 120s);
  EXPECT_EQ(r.code, 0) << r.output;
  r = runCli({"security", "init", short_lived, "--days", "5", "--force"}, 120s);
  EXPECT_EQ(r.code, 0) << r.output;
  const std::string cert = short_lived + "/controller.pem";
  EXPECT_EQ(
      runProgram("/usr/bin/openssl", {"x509", "-in", cert, "-noout", "-checkend", "345600"}).code,
      0);  // valid in 4 days
  EXPECT_EQ(
      runProgram("/usr/bin/openssl", {"x509", "-in", cert, "-noout", "-checkend", "518400"}).code,
      1);  // expired in 6

  const std::string scenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  r = runCli({"run", scenario, "--set", "duration=1.0", "--out", (base / "run").string(),
              "--domain", "125", "--quiet", "--stall-timeout", "60", "--security", dir},
             180s);
  EXPECT_EQ(r.code, 0) << r.output;
  std::ifstream f(base / "run" / "summary.json");
  const auto summary = nlohmann::json::parse(f);
  EXPECT_EQ(summary["end_reason"], "scenario_end");
  EXPECT_EQ(summary["fell"], false);
  EXPECT_EQ(summary["dropped_samples"], 0);
  EXPECT_TRUE(summary["commands_per_state"]["ok"].get<bool>());
  EXPECT_EQ(summary["commands_per_state"]["states"], 1000);
  // and on the wall clock (armed at the start by passid run, the operator)
  r = runCli({"run", scenario, "--mode", "realtime", "--set", "duration=1.5", "--out",
              (base / "realtime").string(), "--domain", "125", "--quiet", "--security", dir},
             180s);
  EXPECT_EQ(r.code, 0) << r.output;
  std::ifstream rf(base / "realtime" / "summary.json");
  const auto realtime = nlohmann::json::parse(rf);
  EXPECT_EQ(realtime["end_reason"], "scenario_end");
  EXPECT_EQ(realtime["fell"], false);
  EXPECT_EQ(realtime["timed_cycles"], 1500);
  // the loop keeps up: 23-57 late of 1500 here, 350 once in a .ci/run; half would be a loop
  // that does not work (the figures of security's cost: tests/benchmarks/README.md)
  EXPECT_LT(realtime["late_commands"].get<long>(), 750) << realtime.dump(1);

  constexpr int kDomain = 130;
  const std::string domain = std::to_string(kDomain);
  FakeComponent component(kDomain, dir);
  r = runCli({"param", "set", "controller", "tasks.com.kp", "60", "61", "62", "--domain", domain,
              "--timeout", "20", "--security", dir});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(component.kp(), (std::vector<double>{60.0, 61.0, 62.0}));
  r = runCli({"param", "set", "controller", "tasks.com.kp", "70", "71", "72", "--domain", domain,
              "--timeout", "5", "--security", dir, "--identity", "observer"});
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("May identity 'observer'"), std::string::npos) << r.output;
  r = runCli({"param", "set", "controller", "tasks.com.kp", "80", "81", "82", "--domain", domain,
              "--timeout", "3"});
  EXPECT_EQ(r.code, 4) << r.output;  // no secured component answers an unsecured tool
  EXPECT_EQ(component.kp(), (std::vector<double>{60.0, 61.0, 62.0}));
  // the observer may not arm the plant: refused before anything is sent
  r = runCli(
      {"arm", "--domain", domain, "--timeout", "5", "--security", dir, "--identity", "observer"});
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("May identity 'observer'"), std::string::npos) << r.output;
  // passid echo reads as the observer with --security, and gets nothing without
  r = runCli({"echo", "parameter_event", "--count", "1", "--timeout", "20", "--domain", domain,
              "--security", dir});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tasks.com.kp"), std::string::npos) << r.output;
  r = runCli({"echo", "parameter_event", "--count", "1", "--timeout", "3", "--domain", domain});
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("tasks.com.kp"), std::string::npos) << r.output;
  fs::remove_all(base);
}

// #19 arm/disarm in real time: a disarmed run holds its posture (PostureHold, nothing of the
// controller applied), `passid arm` blends the controller's torque in over 0.5 s, `passid disarm
// --ramp 0.3` out over 0.3 s; every change is an event naming who. Checked on the plant's own
// record of the torque it applied (robot_state.tau) against the hold law computed here from the
// recorded joint states and the commands on joint_command.
TEST(PassidArm, TheTorqueRampsInAndOutAndNothingIsAppliedBeforeArming) {
  if (const std::string m =
          missingService({"passid-sim", "passid-controller", "passid-monitor", "passid-planner"});
      !m.empty())
    GTEST_SKIP() << m << " is not built in " << PASSID_SERVICES_DIR;
  const fs::path base =
      fs::temp_directory_path() / ("passid_cli_arm_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string domain = "132";
  const std::string scenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  pc::ChildProcess run(
      "run",
      {PASSID_CLI, "run", scenario, "--mode", "realtime", "--disarmed", "--set", "duration=5",
       "--out", (base / "run").string(), "--domain", domain, "--quiet"},
      (base / "run.log").string());
  std::this_thread::sleep_for(1500ms);
  Result r = runCli({"arm", "--domain", domain, "--timeout", "10"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("accepted: sim armed = [1]"), std::string::npos) << r.output;
  std::this_thread::sleep_for(1200ms);
  r = runCli({"disarm", "--ramp", "0.3", "--domain", domain, "--timeout", "10"});
  EXPECT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(run.waitFor(60s)) << pc::fileTail((base / "run.log").string(), 20);
  EXPECT_EQ(run.exitCode(), 0) << pc::fileTail((base / "run.log").string(), 20);

  // the events: who armed and disarmed, when, and the ramps' ends
  std::map<std::string, double> at;
  std::string armed_text;
  {
    std::ifstream f(base / "run" / "topics" / "events.csv");
    for (std::string line; std::getline(f, line);)
      for (const char* kind :
           {"\"armed\"", "\"disarmed\"", "arm_ramp_done", "disarm_ramp_done", "\"fell\""})
        if (line.find(std::string(",\"sim\",") + kind) != std::string::npos ||
            line.find(std::string(",\"sim\",\"") + kind + "\"") != std::string::npos) {
          at[kind] = std::stod(line.substr(0, line.find(',')));  // the last one of each kind
          if (std::string(kind) == "\"armed\"") armed_text = line;
        }
  }
  ASSERT_TRUE(at.count("\"armed\"") && at.count("\"disarmed\"") && at.count("arm_ramp_done") &&
              at.count("disarm_ramp_done"))
      << pc::fileTail((base / "run" / "topics" / "events.csv").string(), 20);
  EXPECT_EQ(at.count("\"fell\""), 0u);  // the hold keeps TALOS standing
  EXPECT_NE(armed_text.find("by passid unsecured"), std::string::npos) << armed_text;
  const double t_arm = at["\"armed\""], t_disarm = at["\"disarmed\""];
  EXPECT_NEAR(at["arm_ramp_done"] - t_arm, 0.5, 0.0015);
  EXPECT_NEAR(at["disarm_ramp_done"] - t_disarm, 0.3, 0.0015);

  // the plant's record: state k+1's tau is what was applied on the step from state k
  auto table = [](const fs::path& file) {
    std::ifstream f(file);
    std::string header;
    std::getline(f, header);
    std::map<std::string, std::size_t> col;
    {
      std::stringstream h(header);
      std::size_t i = 0;
      for (std::string c; std::getline(h, c, ',');) col[c] = i++;
    }
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(f, line);) {
      std::vector<double> row;
      std::stringstream l(line);
      for (std::string c; std::getline(l, c, ',');) row.push_back(std::stod(c));
      rows.push_back(row);
    }
    return std::make_pair(col, rows);
  };
  const auto [sc, states] = table(base / "run" / "topics" / "robot_state.csv");
  const auto [cc, commands] = table(base / "run" / "topics" / "joint_command.csv");
  std::map<long, const std::vector<double>*> command_of;
  for (const auto& c : commands) command_of[static_cast<long>(c[cc.at("seq")])] = &c;
  const auto model = passid::dynamics::buildModelFromUrdfFile(std::string(PASSID_CONFIG_DIR) +
                                                              "/robots/talos/talos.urdf");
  const int nj = model.nj;
  auto joint = [&](const std::vector<double>& s, const char* what, int i) {
    return s[sc.at(what + std::to_string(i))];
  };
  // the hold law (sim_bridge README, "Arm and disarm"), from the posture at its start
  auto hold = [&](const std::vector<double>& s, const std::vector<double>& posture, int i) {
    const double e = model.effort_limit[i];
    const double spring = std::clamp(e / 0.1 * (joint(posture, "q", i) - joint(s, "q", i)), -e, e);
    return spring - e * 0.05 * joint(s, "v", i);
  };
  const std::vector<double>& start = states.front();
  const std::vector<double>* disarm_posture = nullptr;
  int before = 0, ramp_checked = 0, ramp_near = 0, armed_checked = 0, armed_exact = 0;
  double worst_before = 0.0;
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    const auto& s = states[k];
    const auto& applied = states[k + 1];
    const double t = s[sc.at("t")];
    if (disarm_posture == nullptr && t >= t_disarm - 1e-9) disarm_posture = &s;
    if (t < t_arm - 1e-9) {  // disarmed: the hold, and nothing of any command
      for (int i = 0; i < nj; ++i)
        worst_before =
            std::max(worst_before, std::abs(joint(applied, "tau", i) - hold(s, start, i)));
      ++before;
      continue;
    }
    const auto c = command_of.find(static_cast<long>(s[sc.at("seq")]));
    if (c == command_of.end()) continue;
    // the weight the plant gave the controller: the applied torque projected on the segment
    // from the hold to the command
    double num = 0.0, den = 0.0;
    for (int i = 0; i < nj; ++i) {
      const double h = hold(s, start, i);
      const double d = (*c->second)[cc.at("tau" + std::to_string(i))] - h;
      num += (joint(applied, "tau", i) - h) * d;
      den += d * d;
    }
    const double w = den > 0.0 ? num / den : 1.0;
    if (t < t_arm + 0.5 - 0.002) {  // ramping in: the weight rises linearly
      ++ramp_checked;
      if (std::abs(w - (t - t_arm + 0.001) / 0.5) < 0.02) ++ramp_near;
    } else if (t > t_arm + 0.5 + 0.002 && t < t_disarm - 0.002) {  // armed: the command itself
      ++armed_checked;
      if (std::abs(w - 1.0) < 1e-9) ++armed_exact;
    }
  }
  EXPECT_GT(before, 500);
  EXPECT_LT(worst_before, 1e-9) << "a torque other than the hold's before arming";
  // late commands (the newest command is the previous state's) miss the projection: a few % on a
  // quiet machine, 15 % once in a loaded suite run; the blend's own errors miss far more (the
  // weight scaled by 1.3: 42 of 499 ramp steps near)
  EXPECT_GT(ramp_checked, 450);
  EXPECT_GT(ramp_near, ramp_checked * 3 / 4) << ramp_near << " of " << ramp_checked;
  EXPECT_GT(armed_checked, 500);
  EXPECT_GT(armed_exact, armed_checked * 3 / 4) << armed_exact << " of " << armed_checked;
  // fully disarmed: the hold of the posture where the disarm began
  ASSERT_NE(disarm_posture, nullptr);
  int after = 0;
  double worst_after = 0.0;
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    if (states[k][sc.at("t")] < at["disarm_ramp_done"] + 1e-9) continue;
    for (int i = 0; i < nj; ++i)
      worst_after = std::max(worst_after, std::abs(joint(states[k + 1], "tau", i) -
                                                   hold(states[k], *disarm_posture, i)));
    ++after;
  }
  EXPECT_GT(after, 500);
  EXPECT_LT(worst_after, 1e-9);
  fs::remove_all(base);
}

// What a container refuses: an unknown component (2), a process-wide scheduling option for one
// component (2), and passid run --composed with --pin or --rt-priority (2).
TEST(PassidContainer, RefusesWhatItCannotHost) {
  const fs::path exe = fs::path(PASSID_SERVICES_DIR) / "passid-container";
  if (!fs::exists(exe)) GTEST_SKIP() << exe << " is not built";
  auto runExe = [&](const std::vector<std::string>& args) {
    return runProgram(exe.string(), args);
  };
  const std::string scenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  Result r = runExe({"navigator", "--config", scenario});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown component 'navigator'"), std::string::npos) << r.output;
  r = runExe({"planner", "--config", scenario, ":", "controller", "--config", scenario,
              "--rt-priority", "10"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("controller: --rt-priority and --cpus"), std::string::npos) << r.output;
  r = runExe({"planner", "--config", scenario, ":", ":", "sim"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("an empty component"), std::string::npos) << r.output;
  r = runCli({"run", scenario, "--composed", "--pin", "--quiet"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--composed runs them in one"), std::string::npos) << r.output;
}

// A service gets stdin, stdout and stderr of passid's, nothing else: a descriptor passid has
// open without close-on-exec (as the recorder's DDS sockets were) is closed in the child.
TEST(ChildProcess, AServiceInheritsNoDescriptorButItsStandardOnes) {
  const fs::path dir = fs::temp_directory_path() / ("passid_fds_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);  // no O_CLOEXEC
  const std::string probe = "for f in /proc/self/fd/" + std::to_string(pipe_fds[0]) +
                            " /proc/self/fd/" + std::to_string(pipe_fds[1]) +
                            "; do test -e $f && echo inherited $f; done; echo checked";
  pc::ChildProcess child("probe", {"/bin/sh", "-c", probe}, (dir / "probe.log").string());
  ASSERT_TRUE(child.waitFor(std::chrono::seconds(10)));
  EXPECT_EQ(child.exitCode(), 0);
  std::ifstream in(dir / "probe.log");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(log, "checked\n");
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
  fs::remove_all(dir);
}
