// Issue #6, an external DDS tool: passid_cyclone_echo (Eclipse Cyclone DDS, C types from our IDL
// by idlc) receives robot_state and tank_state from planner, controller and sim (Fast DDS) in
// lockstep, over UDP on the loopback (unicast discovery, no multicast), with best-effort readers
// (the 1 kHz writers are best-effort: a reliable reader would never match them).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "passid/cli/child_process.hpp"
#include "passid/cli/security_command.hpp"

using namespace std::chrono_literals;

namespace {

const std::string kScenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
const std::string kServices = PASSID_SERVICES_DIR;
constexpr int kDomain = 160;
constexpr int kSecuredDomain = 161;  // ctest may run the two tests side by side
constexpr int kSamples = 20;

std::vector<std::string> serviceArgs(const std::string& exe, int domain = kDomain) {
  return {kServices + "/" + exe, "--config", kScenario, "--domain", std::to_string(domain)};
}

std::vector<std::string> echoArgs(bool best_effort, int timeout_s = 60, int domain = kDomain) {
  std::vector<std::string> a = {
      PASSID_CYCLONE_ECHO,      "--domain",  std::to_string(domain),   "--count",
      std::to_string(kSamples), "--timeout", std::to_string(timeout_s)};
  if (best_effort) a.push_back("--best-effort");
  return a;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int countLines(const std::string& text, const std::string& prefix) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) ++n;
  return n;
}

// Planner and controller first (their Fast DDS participants take the low participant
// indices), then the echo (Cyclone takes the next free indices), then a 4 s lockstep sim once
// the echo had time to announce itself (SPDPInterval 1 s in cyclonedds_loopback.xml). `extra`
// goes to every service.
struct LoopWithEcho {
  LoopWithEcho(const std::string& logs, int domain, const std::vector<std::string>& extra,
               int echo_timeout_s) {
    ::setenv("CYCLONEDDS_URI", "file://" PASSID_CYCLONE_CONFIG, 1);
    for (const char* n : {"echo", "planner", "controller", "sim"})
      std::remove((logs + n + ".log").c_str());  // the children append
    auto args = [&](const std::string& exe) {
      auto a = serviceArgs(exe, domain);
      a.insert(a.end(), extra.begin(), extra.end());
      return a;
    };
    planner =
        std::make_unique<ChildProcess>("planner", args("passid-planner"), logs + "planner.log");
    controller = std::make_unique<ChildProcess>("controller", args("passid-controller"),
                                                logs + "controller.log");
    std::this_thread::sleep_for(1s);
    echo = std::make_unique<ChildProcess>("echo", echoArgs(true, echo_timeout_s, domain),
                                          logs + "echo.log");
    std::this_thread::sleep_for(2s);
    auto sim_args = args("passid-sim");
    for (const char* a :
         {"--mode", "lockstep", "--duration", "4", "--wait-for", "controller,planner"})
      sim_args.push_back(a);
    sim = std::make_unique<ChildProcess>("sim", sim_args, logs + "sim.log");
  }
  /// Waits for the sim and the echo (2 min each), then stops the controller and the planner.
  void finish() {
    sim_done = sim->waitFor(120s);
    echo_done = echo->waitFor(120s);
    EXPECT_TRUE(controller->stop(5s)) << "the controller did not stop on SIGINT";
    EXPECT_TRUE(planner->stop(5s));
    if (!sim_done) sim->stop(2s);
    if (!echo_done) echo->stop(2s);
  }
  using ChildProcess = passid::cli::ChildProcess;
  std::unique_ptr<ChildProcess> planner, controller, echo, sim;
  bool sim_done = false, echo_done = false;
};

}  // namespace

TEST(CycloneInterop, CycloneEchoReceivesRobotStateAndTankState) {
  const std::string logs = ::testing::TempDir() + "/passid_cyclone_";
  // the loopback configuration documented in idl/README.md ("An external tool")
  LoopWithEcho loop(logs, kDomain, {}, 60);
  loop.finish();
  auto& sim = *loop.sim;
  EXPECT_TRUE(loop.sim_done) << passid::cli::fileTail(logs + "sim.log", 20);
  EXPECT_EQ(sim.exitCode(), 0) << passid::cli::fileTail(logs + "sim.log", 20);
  for (auto* echo : {loop.echo.get()}) {
    const std::string out = readFile(echo->logPath());
    ASSERT_FALSE(echo->running()) << echo->name() << " did not exit\n" << out;
    EXPECT_EQ(echo->exitCode(), 0)
        << echo->name() << " " << echo->describeExit() << "\n"
        << passid::cli::fileTail(echo->logPath(), 30) << "\n--- sim:\n"
        << passid::cli::fileTail(logs + "sim.log", 10) << "\n--- controller:\n"
        << passid::cli::fileTail(logs + "controller.log", 10);
    EXPECT_EQ(countLines(out, "robot_state seq "), kSamples) << out;
    EXPECT_EQ(countLines(out, "tank_state seq "), kSamples) << out;
    EXPECT_NE(out.find("-> ok"), std::string::npos) << out;
    std::cout << echo->name() << ":\n" << passid::cli::fileTail(echo->logPath(), 4) << "\n";
  }
}

// Issue #19: with DDS-Security on, the same Cyclone reader (no security) gets nothing while the
// secured components run their lockstep loop: discovery, state and torques are encrypted, and a
// participant without an identity of the CA is not let in.
TEST(CycloneInterop, AnUnsecuredCycloneReaderGetsNothingFromASecuredSystem) {
  const std::string logs = ::testing::TempDir() + "/passid_cyclone_secured_";
  const std::string dir = ::testing::TempDir() + "/passid_cyclone_security";
  passid::cli::securityInit(dir, true, 2);
  LoopWithEcho loop(logs, kSecuredDomain, {"--security", dir}, 12);
  loop.finish();
  auto& sim = *loop.sim;
  auto& echo = *loop.echo;
  const bool sim_done = loop.sim_done, echo_done = loop.echo_done;
  // the secured loop ran to its end ...
  EXPECT_TRUE(sim_done) << passid::cli::fileTail(logs + "sim.log", 20);
  EXPECT_EQ(sim.exitCode(), 0) << passid::cli::fileTail(logs + "sim.log", 20);
  EXPECT_NE(readFile(logs + "sim.log").find("lockstep 4000 steps"), std::string::npos)
      << passid::cli::fileTail(logs + "sim.log", 20);
  // ... and the Cyclone reader timed out with nothing
  const std::string out = readFile(echo.logPath());
  EXPECT_TRUE(echo_done) << out;
  EXPECT_EQ(echo.exitCode(), 2) << echo.describeExit() << "\n" << out;
  EXPECT_EQ(countLines(out, "robot_state seq "), 0) << out;
  EXPECT_EQ(countLines(out, "tank_state seq "), 0) << out;
  std::filesystem::remove_all(dir);
}
