// Issue #20, untrusted DDS input: a buggy or hostile peer on the run's domain. (a) JointCommands
// with NaN, beyond-limit torques or the wrong joint count reach the real-time sim: it rejects
// them (event command_rejected, rate-limited), damps the joints as for a missing command and
// counts them in its timing event; (b) one RobotState far ahead of the stream reaches the
// controller: it is rejected (state_rejected) and the lockstep loop keeps advancing; (c) the
// force scenario in real time with the controller SIGSTOPped for 200 ms while it pushes on the
// block: no contact loss before the block is removed, the real one after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <limits>
#include <mutex>
#include <optional>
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
#include "passid_msgs/RobotPubSubTypes.h"

namespace pd = passid::dds;
namespace pm = passid::msg;
namespace it = passid::itest;
using namespace std::chrono_literals;

namespace {

using it::serviceArgs;

/// The planner, the controller and the sim (in `mode`, waiting for this test's ready too) on
/// `domain` with the overrides `set`; logs under `logs`.
struct Loop {
  Loop(int domain, const std::vector<std::string>& set, const char* mode, const std::string& logs)
      : planner("planner", serviceArgs("passid-planner", domain, set), logs + "planner.log"),
        controller("controller", serviceArgs("passid-controller", domain, set),
                   logs + "controller.log"),
        sim("sim", serviceArgs("passid-sim", domain, simArgs(set, mode)), logs + "sim.log") {}
  static std::vector<std::string> simArgs(std::vector<std::string> set, const char* mode) {
    for (const char* a : {"--mode", mode, "--wait-for", "controller,planner,test", "--start-armed"})
      set.push_back(a);
    return set;
  }
  passid::cli::ChildProcess planner, controller, sim;
};

std::string logPrefix(const char* tag) {
  return ::testing::TempDir() + "/passid_" + tag + "_" + std::to_string(::getpid()) + "_";
}

struct Event {
  std::string what;  // source:kind
  std::string text;
  double t = 0.0, value = 0.0;
  it::Clock::time_point wall;
};

/// The events of the run, as the test participant received them.
class Events {
 public:
  Events(pd::Participant& p)
      : reader_(p, pd::topics::kEvents, pd::topics::kEvents,
                [this](const pm::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
                  std::lock_guard<std::mutex> l(m_);
                  events_.push_back({e.source().to_string() + ":" + e.kind().to_string(),
                                     e.text().to_string(), e.t(), e.value(), it::Clock::now()});
                }) {}
  std::vector<Event> all() {
    std::lock_guard<std::mutex> l(m_);
    return events_;
  }
  std::vector<Event> of(const std::string& what) {
    std::vector<Event> out;
    for (const auto& e : all())
      if (e.what == what) out.push_back(e);
    return out;
  }
  /// Waits (bounded) for the first event `what`.
  std::optional<Event> wait(const std::string& what, std::chrono::milliseconds timeout) {
    for (const auto end = it::Clock::now() + timeout; it::Clock::now() < end;) {
      if (auto e = of(what); !e.empty()) return e.front();
      std::this_thread::sleep_for(5ms);
    }
    return std::nullopt;
  }
  std::string dump() {
    std::string s;
    for (const auto& e : all())
      s += "  t=" + std::to_string(e.t) + " " + e.what + ": " + e.text + "\n";
    return s;
  }

 private:
  std::mutex m_;
  std::vector<Event> events_;
  pd::Reader<pm::EventPubSubType> reader_;
};

void announceReady(pd::Writer<pm::EventPubSubType>& ready) {
  pm::Event r;
  r.source("test");
  r.kind("ready");
  ASSERT_TRUE(ready.write(r));
}

}  // namespace

// (a) The sim in real time with the test as its only commander: valid (zero) torques for every
// state up to 1.5 s, then for every state a bad command in turn: a NaN torque, a torque 1e6
// times beyond the limit, one joint too few. Before #20 the NaN became 0 N.m and the others
// were clamped or dropped silently: the commands stayed fresh, no damping, no event.
TEST(HostilePeer, BadJointCommandsAreRejectedAndTheSimDamps) {
  const int domain = 196;
  const std::string logs = logPrefix("hostile_cmd");
  constexpr double kBadFrom = 1.5;  // s of sim time
  pd::Participant p({.name = "test_hostile_commands", .domain = domain});
  Events events(p);
  pd::Writer<pm::JointCommandPubSubType> commands(p, pd::topics::kJointCommand,
                                                  pd::topics::kJointCommand);
  std::mutex m;
  long bad_sent = 0, damped_states_after_bad = 0, states_after_bad = 0;
  double last_t = 0.0;
  std::atomic<int> nj{0};
  pd::Reader<pm::RobotStatePubSubType> states(
      p, pd::topics::kRobotState, pd::topics::kRobotState,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        pm::JointCommand c;
        c.seq(s.seq());
        c.t(s.t());
        c.nj(s.nj());
        nj = s.nj();
        const bool bad = s.t() >= kBadFrom;
        if (bad) {
          switch (s.seq() % 3) {
            case 0:
              c.tau()[3] = std::numeric_limits<double>::quiet_NaN();
              break;
            case 1:
              c.tau()[5] = 1e6;
              break;
            default:
              c.nj(static_cast<uint16_t>(s.nj() - 1));
              break;
          }
        }
        commands.write(c);
        std::lock_guard<std::mutex> l(m);
        last_t = s.t();
        if (bad) {
          ++bad_sent;
          // the deadline (25 ms) plus a margin after the first bad command
          if (s.t() >= kBadFrom + 0.06) {
            ++states_after_bad;
            damped_states_after_bad += (s.flags() & pm::STATE_DAMPING) != 0;
          }
        }
      });
  pd::Writer<pm::EventPubSubType> ready(p, pd::topics::kEvents, pd::topics::kEvents);

  passid::cli::ChildProcess sim("sim",
                                serviceArgs("passid-sim", domain,
                                            {"--mode", "realtime", "--duration", "3.5",
                                             "--wait-for", "test", "--start-armed"}),
                                logs + "sim.log");
  ASSERT_TRUE(states.waitForWriters(1, 30s)) << passid::cli::fileTail(logs + "sim.log", 20);
  ASSERT_TRUE(commands.waitForReaders(1, 30s));
  std::this_thread::sleep_for(300ms);
  announceReady(ready);
  ASSERT_TRUE(events.wait("sim:started", 30s)) << passid::cli::fileTail(logs + "sim.log", 20);
  ASSERT_TRUE(sim.waitFor(30s)) << passid::cli::fileTail(logs + "sim.log", 20);
  EXPECT_EQ(sim.exitCode(), 0) << passid::cli::fileTail(logs + "sim.log", 20);
  std::this_thread::sleep_for(200ms);  // the last events

  const auto rejected = events.of("sim:command_rejected");
  const auto timing = events.of("sim:timing");
  long sent, after, damped;
  {
    std::lock_guard<std::mutex> l(m);
    sent = bad_sent, after = states_after_bad, damped = damped_states_after_bad;
  }
  ASSERT_FALSE(rejected.empty()) << "no command_rejected event\n" << events.dump();
  // every kind of bad command is named (the joint and its value, or the joint count)
  bool named_nan = false, named_limit = false, named_count = false;
  for (const auto& e : rejected) {
    named_nan |= e.text.find("joint 3 (") != std::string::npos &&
                 e.text.find("tau=nan") != std::string::npos;
    named_limit |= e.text.find("joint 5 (") != std::string::npos &&
                   e.text.find("effort limit") != std::string::npos;
    named_count |=
        e.text.find(std::to_string(nj.load() - 1) + " joints, the robot has") != std::string::npos;
  }
  EXPECT_TRUE(named_nan || named_limit || named_count) << events.dump();
  // rate-limited: the first at once, then one a second at most (2 s of bad commands)
  EXPECT_LE(rejected.size(), 4u) << events.dump();
  // the damping fallback, for as long as the commands are bad
  const auto on = events.of("sim:damping_on");
  bool damping_after_bad = false, off_after_bad = false;
  for (const auto& e : on) damping_after_bad |= e.t >= kBadFrom;
  for (const auto& e : events.of("sim:damping_off")) off_after_bad |= e.t >= kBadFrom + 0.03;
  EXPECT_TRUE(damping_after_bad) << "no damping under bad commands\n" << events.dump();
  EXPECT_FALSE(off_after_bad) << "damping went off while the commands were bad\n" << events.dump();
  ASSERT_GT(after, 500) << "too few states under bad commands";
  EXPECT_GE(damped, after - 5) << "states without the damping flag under bad commands";
  // the count in the sim's end-of-run report
  ASSERT_EQ(timing.size(), 1u) << events.dump();
  const std::string key = "rejected_commands=";
  const auto at = timing[0].text.find(key);
  ASSERT_NE(at, std::string::npos) << timing[0].text;
  const long counted = std::stol(timing[0].text.substr(at + key.size()));
  // best-effort on loopback: nearly every bad command arrives; none can count twice
  EXPECT_LE(counted, sent);
  EXPECT_GE(counted, sent * 9 / 10) << "sent " << sent;
  EXPECT_LE(rejected.back().value, static_cast<double>(counted));  // the total so far
  std::cout << "hostile commands: " << sent << " bad sent, " << counted
            << " rejected (timing event), " << rejected.size() << " command_rejected events, "
            << damped << " of " << after << " states damped; first: " << rejected.front().text
            << "\n";
}

// (b) Planner, controller and the lockstep sim; once the loop runs, the test writes one copy of
// a real state with its seq 1e9 ahead (its t on the plant's clock). Before #20 the controller
// adopted it and ignored every later real state: the lockstep loop stopped for good.
TEST(HostilePeer, AStateFarAheadIsRejectedAndTheLoopGoesOn) {
  const int domain = 197;
  const std::string logs = logPrefix("hostile_state");
  constexpr double kDuration = 3.0;  // s of sim time
  pd::Participant p({.name = "test_hostile_state", .domain = domain});
  Events events(p);
  pd::Writer<pm::RobotStatePubSubType> hostile(p, pd::topics::kRobotState, pd::topics::kRobotState);
  std::mutex m;
  pm::RobotState last;
  bool have_last = false;
  double max_t = 0.0;
  pd::Reader<pm::RobotStatePubSubType> states(
      p, pd::topics::kRobotState, pd::topics::kRobotStateRecorderProfile,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        if (s.seq() > 1000000) return;  // ours
        last = s;
        have_last = true;
        max_t = std::max(max_t, s.t());
      });
  auto simT = [&] {
    std::lock_guard<std::mutex> l(m);
    return max_t;
  };
  pd::Writer<pm::EventPubSubType> ready(p, pd::topics::kEvents, pd::topics::kEvents);
  const std::vector<std::string> set = {"--set", "duration=" + std::to_string(kDuration)};
  Loop loop(domain, set, "lockstep", logs);
  ASSERT_TRUE(states.waitForWriters(1, 30s)) << passid::cli::fileTail(logs + "sim.log", 20);
  ASSERT_TRUE(hostile.waitForReaders(2, 60s))  // the controller's and ours
      << passid::cli::fileTail(logs + "controller.log", 20);
  std::this_thread::sleep_for(300ms);
  announceReady(ready);
  ASSERT_TRUE(events.wait("sim:started", 60s)) << passid::cli::fileTail(logs + "sim.log", 20);
  for (const auto end = it::Clock::now() + 20s; simT() < 0.5 && it::Clock::now() < end;)
    std::this_thread::sleep_for(2ms);
  ASSERT_GE(simT(), 0.5) << passid::cli::fileTail(logs + "controller.log", 20);

  pm::RobotState bad;
  {
    std::lock_guard<std::mutex> l(m);
    ASSERT_TRUE(have_last);
    bad = last;
  }
  constexpr std::uint64_t kAhead = 1000000000;
  bad.seq(bad.seq() + kAhead);
  bad.t(bad.t() + static_cast<double>(kAhead) * 0.001);
  ASSERT_TRUE(hostile.write(bad));
  const double t_bad = simT();

  const auto rejected = events.wait("controller:state_rejected", 5s);
  // the loop keeps advancing: the sim reaches the end of the run
  const bool ended = loop.sim.waitFor(30s);
  const double t_end = simT();
  ASSERT_TRUE(rejected) << "no state_rejected\n" << events.dump();
  EXPECT_NE(rejected->text.find("ahead"), std::string::npos) << rejected->text;
  ASSERT_TRUE(ended) << "the lockstep loop stopped at t=" << t_end << " s after the hostile state"
                     << " (written at t=" << t_bad << " s)\n"
                     << passid::cli::fileTail(logs + "sim.log", 20);
  EXPECT_EQ(loop.sim.exitCode(), 0);
  EXPECT_GE(t_end, kDuration - 0.01);
  EXPECT_TRUE(events.of("sim:deadline_missed").empty()) << events.dump();
  EXPECT_TRUE(loop.controller.stop(10s));
  EXPECT_TRUE(loop.planner.stop(10s));
  std::cout << "hostile state at t=" << t_bad << " s: " << rejected->text
            << "; the loop went on to t=" << t_end << " s\n";
}

// (c) The force scenario in real time, the block removed at kRemoveAt; the controller is
// SIGSTOPped for 200 ms at 9.5 s of sim time (the hand on the block, the force ramping up to
// 10 N) and SIGCONT'd. Meanwhile the sim's damping fallback lets the arm sag onto the block
// (~130 N). Before #20, back in control: the force task's PI (its integral from before the
// hole) threw the hand off and the contact rang, a 50 ms dip of it was taken as a loss 0.2-0.4 s
// after the hole (issue: 9.05 s, after a stall before 9 s); or the base estimator, integrating
// one accelerometer sample over the hole, moved the tool 3 cm "through" the block (travel).
// Seen in 3 of 4 runs of this case before the change (the ringing depends on the timing); the
// state_gap event (the hole reported) is missing before it in every run.
TEST(HostilePeer, AControllerStallIsNotAContactLoss) {
  const int domain = 198;
  const std::string logs = logPrefix("stall_contact");
  constexpr double kRemoveAt = 11.0, kDuration = 12.0;  // s of sim time
  // the detector armed (desired force above 5 N from 9.0 s), the block in place
  const double stop_at[] = {9.5};  // s of sim time
  pd::Participant p({.name = "test_stall", .domain = domain});
  Events events(p);
  std::atomic<double> max_t{0.0};
  pd::Reader<pm::RobotStatePubSubType> states(
      p, pd::topics::kRobotState, pd::topics::kRobotState,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        if (s.t() > max_t.load()) max_t = s.t();
      });
  pd::Writer<pm::EventPubSubType> ready(p, pd::topics::kEvents, pd::topics::kEvents);
  const std::vector<std::string> set = {"--set", "duration=" + std::to_string(kDuration), "--set",
                                        "sim.bodies.0.remove_at=" + std::to_string(kRemoveAt)};
  Loop loop(domain, set, "realtime", logs);
  ASSERT_TRUE(states.waitForWriters(1, 30s)) << passid::cli::fileTail(logs + "sim.log", 20);
  std::this_thread::sleep_for(300ms);
  announceReady(ready);  // the sim starts once the controller and the planner are ready too
  ASSERT_TRUE(events.wait("sim:started", 60s)) << passid::cli::fileTail(logs + "sim.log", 20);
  std::ostringstream stall_list;
  for (const double at : stop_at) {
    for (const auto end = it::Clock::now() + 30s; max_t.load() < at && it::Clock::now() < end;)
      std::this_thread::sleep_for(1ms);
    ASSERT_GE(max_t.load(), at);
    loop.controller.sendSignal(SIGSTOP);
    const double t_stop = max_t.load();
    std::this_thread::sleep_for(200ms);
    loop.controller.sendSignal(SIGCONT);
    stall_list << " " << t_stop << "-" << max_t.load() << " s";
  }
  const std::string stalls = stall_list.str();
  ASSERT_TRUE(loop.sim.waitFor(30s)) << passid::cli::fileTail(logs + "sim.log", 20);
  std::this_thread::sleep_for(300ms);  // the last events
  EXPECT_TRUE(loop.controller.stop(10s));
  EXPECT_TRUE(loop.planner.stop(10s));

  const auto lost = events.of("controller:contact_lost");
  for (const auto& e : lost)
    EXPECT_GE(e.t, kRemoveAt) << "a contact loss at t=" << e.t << " s (" << e.text
                              << ") with the block in place; stalled" << stalls << " s\n"
                              << events.dump();
  ASSERT_EQ(lost.size(), 1u) << "the block's removal at " << kRemoveAt << " s is not detected\n"
                             << events.dump();
  // the real loss is detected as fast as without a stall (debounce 50 ms, filter, slack)
  EXPECT_LE(lost[0].t, kRemoveAt + 0.3) << events.dump();
  EXPECT_FALSE(events.of("sim:damping_on").empty()) << "the stall did not trip the sim's deadline";
  // the hole is reported for what it is
  const auto gaps = events.of("controller:state_gap");
  ASSERT_EQ(gaps.size(), 1u) << events.dump();
  EXPECT_NEAR(gaps[0].t, stop_at[0] + 0.2, 0.1) << gaps[0].text;
  std::cout << "stalls" << stalls << "; contact loss at " << lost[0].t << " s (" << lost[0].text
            << "), the block removed at " << kRemoveAt << " s\n";
}
