// Issue #6: real-time mode. Planner, controller and sim (--mode realtime) as processes; after
// ~3 s the controller is SIGKILLed: the sim must switch to the damping fallback (event
// damping_on) within the command deadline plus a margin; a new controller process then resumes
// control (damping_off) and robot_state keeps flowing.
//
// Margin (the default deadline is 25 ms): the sim's 1 kHz sleep_until loop on this VM
// overruns 1 ms in ~2% of periods, up to ~12 ms, so the trip can come up to one such overrun
// after the deadline; the damping_on event then crosses to this process (shared-memory
// transport, a few 100 us, ms on a loaded machine) and the test's own SIGKILL/clock reading
// add scheduling noise. 25 ms deadline + 12 ms overrun + ~13 ms delivery/scheduling -> 50 ms
// budget from the kill, which still tells a working fallback (~25 ms) from a broken one
// (liveliness, 1 s, or never).
//
// Damping: the sim's default fallback (10 N.m.s/rad) lets TALOS collapse ~0.5 s after the trip
// (sim event "fell", base below 0.55 m), and a new controller process needs 0.1-0.4 s on this
// VM to send its first command (it hears the sim and the planner from their next discovery
// announcement, every 200 ms; with 1 s it took up to 0.8 s, and TALOS fell meanwhile). One
// that starts on a robot already on the ground cannot plan the scenario from there (it
// rebuilds at the current state, the hand goal is then out of reach). The test runs the
// fallback at 50 N.m.s/rad, which slows the collapse to ~1 s, so the restart catches TALOS
// still standing; the joint speeds under it are checked to stay sane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "integration_util.hpp"
#include "passid/cli/child_process.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"

namespace pd = passid::dds;
namespace pm = passid::msg;
namespace it = passid::itest;
using namespace std::chrono_literals;

namespace {

using passid::itest::serviceArgs;
constexpr double kDeadlineMs = 25.0;    // the sim's default --deadline-ms
constexpr double kMarginMs = 25.0;      // see the header comment
constexpr const char* kDamping = "50";  // N.m.s/rad (see the header comment)

struct TimedEvent {
  std::string what;  // source:kind
  it::Clock::time_point wall;
  double t;
};

struct Observed {
  std::mutex m;
  long states = 0;
  it::Clock::time_point last_state{}, last_command{};
  double last_t = 0.0;
  bool after_kill = false;
  double max_joint_speed_after_kill = 0.0;  // rad/s, until the new controller took over
  std::vector<TimedEvent> events;
  /// The first event `what` received at or after `after`; nullptr when none.
  const TimedEvent* find(const std::string& what, it::Clock::time_point after) {
    for (const auto& e : events)
      if (e.what == what && e.wall >= after) return &e;
    return nullptr;
  }
};

}  // namespace

TEST(RealtimeDeadline, KilledControllerTripsDampingAndARestartResumes) {
  const int domain = 170;
  const std::string logs =
      ::testing::TempDir() + "/passid_realtime_" + std::to_string(::getpid()) + "_";
  for (const char* n : {"planner", "controller", "controller2", "sim"})
    std::filesystem::remove(logs + n + ".log");
  Observed seen;
  pd::Participant p({.name = "test_observer", .domain = domain});
  pd::Reader<pm::RobotStatePubSubType> states(
      p, pd::topics::kRobotState, pd::topics::kRobotStateRecorderProfile,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        ++seen.states;
        seen.last_state = it::Clock::now();
        seen.last_t = s.t();
        if (seen.after_kill)
          for (double v : s.v())
            seen.max_joint_speed_after_kill =
                std::max(seen.max_joint_speed_after_kill, std::abs(v));
      });
  pd::Reader<pm::JointCommandPubSubType> commands(
      p, pd::topics::kJointCommand, pd::topics::kJointCommandRecorderProfile,
      [&](const pm::JointCommand&, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        seen.last_command = it::Clock::now();
      });
  pd::Reader<pm::EventPubSubType> events(
      p, pd::topics::kEvents, pd::topics::kEvents,
      [&](const pm::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
        const auto now = it::Clock::now();
        std::lock_guard<std::mutex> l(seen.m);
        seen.events.push_back({e.source().to_string() + ":" + e.kind().to_string(), now, e.t()});
      });
  pd::Writer<pm::EventPubSubType> ready(p, pd::topics::kEvents, pd::topics::kEvents);
  auto waitEvent = [&](const std::string& what, it::Clock::time_point after,
                       std::chrono::milliseconds timeout) -> std::optional<TimedEvent> {
    const auto end = it::Clock::now() + timeout;
    while (it::Clock::now() < end) {
      {
        std::lock_guard<std::mutex> l(seen.m);
        if (const auto* e = seen.find(what, after)) return *e;
      }
      std::this_thread::sleep_for(200us);
    }
    return std::nullopt;
  };

  passid::cli::ChildProcess planner("planner", serviceArgs("passid-planner", domain),
                                    logs + "planner.log");
  auto controller = std::make_unique<passid::cli::ChildProcess>(
      "controller", serviceArgs("passid-controller", domain), logs + "controller.log");
  auto sim_args = serviceArgs("passid-sim", domain);
  for (const char* a : {"--mode", "realtime", "--duration", "12", "--damping", kDamping,
                        "--wait-for", "controller,planner,test", "--start-armed"})
    sim_args.push_back(a);
  passid::cli::ChildProcess sim("sim", sim_args, logs + "sim.log");

  ASSERT_TRUE(states.waitForWriters(1, 30s)) << passid::cli::fileTail(logs + "sim.log", 20);
  ASSERT_TRUE(commands.waitForWriters(1, 60s))
      << passid::cli::fileTail(logs + "controller.log", 20);
  std::this_thread::sleep_for(300ms);
  const auto t_ready = it::Clock::now();
  pm::Event r;
  r.source("test");
  r.kind("ready");
  ASSERT_TRUE(ready.write(r));
  const auto started = waitEvent("sim:started", t_ready - 1s, 30s);
  ASSERT_TRUE(started) << passid::cli::fileTail(logs + "sim.log", 20);

  // ~3 s of closed loop
  std::this_thread::sleep_for(3s);
  long states_before_kill;
  int damping_before_kill = 0;
  {
    std::lock_guard<std::mutex> l(seen.m);
    states_before_kill = seen.states;
    for (const auto& e : seen.events) damping_before_kill += e.what == "sim:damping_on";
  }
  EXPECT_GT(states_before_kill, 1500) << "the real-time loop runs far slower than 1 kHz";
  // a loaded machine can delay a command past the deadline now and then (a damping_on soon
  // followed by damping_off): kill while the sim is under control
  auto damping = [&] {
    std::lock_guard<std::mutex> l(seen.m);
    int n = 0;
    for (const auto& e : seen.events)
      n += e.what == "sim:damping_on" ? 1 : e.what == "sim:damping_off" ? -1 : 0;
    return n > 0;
  };
  for (const auto end = it::Clock::now() + 3s; damping() && it::Clock::now() < end;)
    std::this_thread::sleep_for(1ms);
  ASSERT_FALSE(damping()) << "the sim stays in the damping mode with the controller running\n"
                          << passid::cli::fileTail(logs + "sim.log", 20);

  // SIGKILL the controller: no goodbye, the commands just stop
  {
    std::lock_guard<std::mutex> l(seen.m);
    seen.after_kill = true;
  }
  controller->sendSignal(SIGKILL);
  const auto t_kill = it::Clock::now();
  const auto on = waitEvent("sim:damping_on", t_kill, 3s);
  ASSERT_TRUE(on) << "no damping_on within 3 s of the kill\n"
                  << passid::cli::fileTail(logs + "sim.log", 20);
  const double latency_kill = it::ms(on->wall - t_kill);
  double latency_last_command;
  {
    std::lock_guard<std::mutex> l(seen.m);
    latency_last_command = it::ms(on->wall - seen.last_command);
  }
  EXPECT_LE(latency_kill, kDeadlineMs + kMarginMs)
      << "damping_on came " << latency_kill << " ms after the kill";
  ASSERT_TRUE(controller->waitFor(5s));

  // a new controller process: it rebuilds at the current state and commands resume
  const auto t_restart = it::Clock::now();
  controller = std::make_unique<passid::cli::ChildProcess>(
      "controller2", serviceArgs("passid-controller", domain), logs + "controller2.log");
  const auto off = waitEvent("sim:damping_off", t_restart, 20s);
  double max_speed;
  bool fell_before_takeover;
  {
    std::lock_guard<std::mutex> l(seen.m);
    seen.after_kill = false;
    max_speed = seen.max_joint_speed_after_kill;
    const auto* f = seen.find("sim:fell", t_kill);
    fell_before_takeover = f != nullptr && (!off || f->wall < off->wall);
  }
  EXPECT_FALSE(fell_before_takeover)
      << "TALOS fell before the new controller took over (restart too slow for the fallback)";
  ASSERT_TRUE(off) << "no damping_off within 20 s of the restart\n"
                   << passid::cli::fileTail(logs + "controller2.log", 20) << "\n"
                   << passid::cli::fileTail(logs + "sim.log", 20);
  const double restart_s = it::ms(off->wall - t_restart) / 1000.0;
  // the event, or (a fresh writer's first transient-local sample can be lost, Fast DDS #3822;
  // seen once) the same event in the controller's log, which EventWriter writes too
  const auto rebuilt = waitEvent("controller:rebuilt", t_restart, 3s);
  const bool logged =
      passid::cli::fileTail(logs + "controller2.log", 50).find(" rebuilt") != std::string::npos;
  EXPECT_TRUE(rebuilt || logged) << "the new controller did not rebuild at the current state";
  if (!rebuilt && logged) std::cout << "note: 'rebuilt' in the log but not on the events topic\n";
  EXPECT_LT(max_speed, 20.0) << "the damping fallback made a joint spin at " << max_speed
                             << " rad/s";

  // robot_state keeps flowing, and the commands with it
  long states_at_off;
  {
    std::lock_guard<std::mutex> l(seen.m);
    states_at_off = seen.states;
  }
  std::this_thread::sleep_for(500ms);
  {
    std::lock_guard<std::mutex> l(seen.m);
    EXPECT_GT(seen.states - states_at_off, 350) << "robot_state stalled after the restart";
    EXPECT_LT(it::ms(it::Clock::now() - seen.last_command), 100.0) << "commands stopped again";
  }

  // the end of the scenario (12 s of sim time in real time) stops the sim
  ASSERT_TRUE(sim.waitFor(20s)) << passid::cli::fileTail(logs + "sim.log", 20);
  EXPECT_EQ(sim.exitCode(), 0) << passid::cli::fileTail(logs + "sim.log", 20);
  EXPECT_TRUE(controller->stop(5s)) << "the restarted controller did not stop on SIGINT";
  EXPECT_TRUE(planner.stop(5s));
  EXPECT_EQ(controller->exitCode(), 0) << passid::cli::fileTail(logs + "controller2.log", 20);

  std::lock_guard<std::mutex> l(seen.m);
  int fell = 0;
  for (const auto& e : seen.events) fell += e.what == "sim:fell";
  std::cout << "realtime: " << states_before_kill << " states in the first ~3 s, "
            << damping_before_kill << " damping_on before the kill; damping_on " << latency_kill
            << " ms after the SIGKILL (" << latency_last_command
            << " ms after the last command the test saw, deadline " << kDeadlineMs
            << " ms); max joint speed under damping " << max_speed << " rad/s; damping_off "
            << restart_s << " s after the restart; " << (fell ? "TALOS fell" : "TALOS did not fall")
            << "; last sim t " << seen.last_t << "\n";
}
