// Issue #6: two hosts. Two network namespaces joined by a veth pair stand for two machines: a
// Fast DDS discovery server, the sim (real-time) and the planner in namespace A, the controller
// in namespace B, all clients of the server (profile passid_discovery_client: UDP only, no data
// sharing, so nothing crosses through /dev/shm). The loop must run over the link; cutting the
// link must trip the sim's command deadline and its damping fallback within the deadline plus a
// margin; bringing the link back must resume control.
//
// The observer is the sim's own log ("passid-sim: t=... <event>", written unbuffered to stderr
// the moment the event is published): `passid echo` has no --discovery-server option, and a
// participant of this process would live in the host's namespace, outside both "hosts".
// Margin (default deadline 25 ms): one overrun of the sim's 1 kHz sleep_until loop on this VM
// (up to ~12 ms), the 1 ms log polling and scheduling noise -> 25 ms + 25 ms, counted from the
// moment `ip link set down` returned.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <thread>

#include "integration_util.hpp"
#include "passid/cli/child_process.hpp"

namespace it = passid::itest;
using namespace std::chrono_literals;

namespace {

const std::string kScenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
const std::string kServices = PASSID_SERVICES_DIR;
constexpr double kDeadlineMs = 25.0;  // the sim's default --deadline-ms
constexpr double kMarginMs = 25.0;

std::string findDiscoveryServer() {
  for (const char* p : {"/usr/bin/fast-discovery-server", "/usr/local/bin/fast-discovery-server"})
    if (::access(p, X_OK) == 0) return p;
  return "";
}

}  // namespace

TEST(TwoHosts, LoopOverAVethLinkAndACutLinkTripsDamping) {
  if (const std::string why = it::netnsUnavailable(); !why.empty()) GTEST_SKIP() << why;
  const std::string server_exe = findDiscoveryServer();
  if (server_exe.empty()) GTEST_SKIP() << "no fast-discovery-server (Debian's fastdds-tools)";

  const it::NetnsPair net("th");  // destroyed last: the children below stop first
  ASSERT_TRUE(net.error().empty()) << net.error();
  const int domain = 171;
  const int port = 11811;
  const std::string server = net.ipA() + ":" + std::to_string(port);
  const std::string logs =
      ::testing::TempDir() + "/passid_two_hosts_" + std::to_string(::getpid()) + "_";
  for (const char* n : {"server", "planner", "controller", "sim"})
    std::filesystem::remove(logs + n + ".log");
  const std::string sim_log = logs + "sim.log";
  auto service = [&](const std::string& exe) {
    return std::vector<std::string>{
        kServices + "/" + exe,  "--config",           kScenario, "--domain",
        std::to_string(domain), "--discovery-server", server};
  };

  passid::cli::ChildProcess discovery(
      "discovery_server",
      it::NetnsPair::in(net.a(),
                        {server_exe, "-i", "0", "-l", net.ipA(), "-p", std::to_string(port)}),
      logs + "server.log");
  std::this_thread::sleep_for(300ms);
  ASSERT_TRUE(discovery.running()) << passid::cli::fileTail(logs + "server.log", 20);

  auto sim_args = service("passid-sim");
  for (const char* a : {"--mode", "realtime", "--duration", "60", "--wait-for",
                        "controller,planner", "--start-armed"})
    sim_args.push_back(a);
  passid::cli::ChildProcess sim("sim", it::NetnsPair::in(net.a(), sim_args), sim_log);
  passid::cli::ChildProcess planner(
      "planner", it::NetnsPair::in(net.a(), service("passid-planner")), logs + "planner.log");
  passid::cli::ChildProcess controller("controller",
                                       it::NetnsPair::in(net.b(), service("passid-controller")),
                                       logs + "controller.log");

  // the sim starts its loop once the controller (across the link) and the planner are ready
  const auto t_started = it::waitForLine(sim_log, " started", 0, 90s, 2ms);
  ASSERT_NE(t_started, it::Clock::time_point::max())
      << "the sim did not start\nsim:\n"
      << passid::cli::fileTail(sim_log, 20) << "\ncontroller:\n"
      << passid::cli::fileTail(logs + "controller.log", 20) << "\nserver:\n"
      << passid::cli::fileTail(logs + "server.log", 20);

  // the loop runs: 3 s, and then the sim is under control (on a loaded machine a command can
  // miss the deadline now and then: a damping_on soon followed by damping_off)
  std::this_thread::sleep_for(3s);
  ASSERT_TRUE(sim.poll() == false && controller.poll() == false)
      << passid::cli::fileTail(sim_log, 20) << passid::cli::fileTail(logs + "controller.log", 20);
  int on0 = 0, off0 = 0;
  for (const auto end = it::Clock::now() + 3s; it::Clock::now() < end;) {
    on0 = it::countLines(sim_log, " damping_on");
    off0 = it::countLines(sim_log, " damping_off");
    if (on0 == off0) break;
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_EQ(on0, off0) << "the sim stays in the damping mode: commands do not cross the link\n"
                       << passid::cli::fileTail(sim_log, 20);
  const int trips_before_cut = on0;

  // cut the link
  const auto t_before_cut = it::Clock::now();
  ASSERT_TRUE(net.setLinkA(false));
  const auto t_cut = it::Clock::now();
  const auto t_on = it::waitForLine(sim_log, " damping_on", on0, 5s, 1ms);
  ASSERT_NE(t_on, it::Clock::time_point::max()) << "no damping_on within 5 s of the cut\n"
                                                << passid::cli::fileTail(sim_log, 20);
  const double latency = it::ms(t_on - t_cut), latency_before = it::ms(t_on - t_before_cut);
  EXPECT_LE(latency, kDeadlineMs + kMarginMs) << "damping_on " << latency << " ms after the cut";

  // the link back: the same participants (within their 10 s lease) resume the loop
  std::this_thread::sleep_for(500ms);
  const auto t_up = it::Clock::now();
  ASSERT_TRUE(net.setLinkA(true));
  const auto t_off = it::waitForLine(sim_log, " damping_off", off0, 10s, 2ms);
  EXPECT_NE(t_off, it::Clock::time_point::max())
      << "no damping_off within 10 s of the link coming back\n"
      << passid::cli::fileTail(sim_log, 20);
  const double recovery_s =
      t_off == it::Clock::time_point::max() ? -1.0 : it::ms(t_off - t_up) / 1000.0;

  // stop everything cleanly
  const auto killed = passid::cli::stopAll({&controller, &planner, &sim, &discovery}, 5s);
  for (const auto& k : killed)
    if (k != "discovery_server") ADD_FAILURE() << k << " did not stop on SIGINT";
  EXPECT_EQ(sim.exitCode(), 0) << passid::cli::fileTail(sim_log, 20);
  EXPECT_EQ(controller.exitCode(), 0) << passid::cli::fileTail(logs + "controller.log", 20);
  // the controller in B computed a command for the states of A: "passid-controller: N cycles"
  long cycles = -1;
  for (const auto& l : it::lines(logs + "controller.log"))
    if (const auto k = l.find("passid-controller: ");
        k != std::string::npos && l.find(" cycles") != std::string::npos)
      cycles = std::atol(l.c_str() + k + 19);
  EXPECT_GT(cycles, 1500) << passid::cli::fileTail(logs + "controller.log", 20);
  std::cout << "two hosts (" << net.a() << " " << net.ipA() << " | " << net.b() << " " << net.ipB()
            << "): " << trips_before_cut << " deadline trips before the cut; damping_on " << latency
            << " ms after the cut returned (" << latency_before
            << " ms after it was issued, deadline " << kDeadlineMs << " ms); damping_off "
            << recovery_s << " s after the link came back; " << cycles
            << " controller cycles across the link\n";
}
