// Issue #6: sim, controller and planner as processes in lockstep over DDS for 5 s of sim time:
// TALOS stays balanced, every state gets exactly one command, no deadline is missed.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <mutex>
#include <set>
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
using namespace std::chrono_literals;

namespace {

using passid::itest::serviceArgs;

struct Observed {
  std::mutex m;
  std::map<uint64_t, int> commands_per_seq;
  std::map<uint64_t, std::vector<double>> first_tau;  // a re-sent command must be the same one
  int resent_different = 0;
  std::set<uint64_t> states;
  double min_base_height = 1e9, last_t = 0.0;
  std::vector<std::string> events;
};

}  // namespace

TEST(LockstepLoop, FiveSecondsBalancedOneCommandPerState) {
  const int domain = 150;
  const std::string logs = ::testing::TempDir() + "/passid_lockstep_";
  Observed seen;
  pd::Participant p({.name = "test_observer", .domain = domain});
  pd::Reader<pm::RobotStatePubSubType> states(
      p, pd::topics::kRobotState, pd::topics::kRobotStateRecorderProfile,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        seen.states.insert(s.seq());
        seen.min_base_height = std::min(seen.min_base_height, s.base_position().z());
        seen.last_t = s.t();
      });
  pd::Reader<pm::JointCommandPubSubType> commands(
      p, pd::topics::kJointCommand, pd::topics::kJointCommandRecorderProfile,
      [&](const pm::JointCommand& c, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        std::vector<double> tau(c.tau().begin(), c.tau().begin() + c.nj());
        auto [it, fresh] = seen.first_tau.emplace(c.seq(), tau);
        if (fresh)
          ++seen.commands_per_seq[c.seq()];
        else if (it->second != tau)
          ++seen.resent_different;
      });
  pd::Reader<pm::EventPubSubType> events(
      p, pd::topics::kEvents, pd::topics::kEvents,
      [&](const pm::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        seen.events.push_back(e.source().to_string() + ":" + e.kind().to_string());
      });
  pd::Writer<pm::EventPubSubType> ready(p, pd::topics::kEvents, pd::topics::kEvents);

  passid::cli::ChildProcess planner("planner", serviceArgs("passid-planner", domain),
                                    logs + "planner.log");
  passid::cli::ChildProcess controller("controller", serviceArgs("passid-controller", domain),
                                       logs + "controller.log");
  auto sim_args = serviceArgs("passid-sim", domain);
  for (const char* a :
       {"--mode", "lockstep", "--duration", "5", "--wait-for", "controller,planner,test"})
    sim_args.push_back(a);
  passid::cli::ChildProcess sim("sim", sim_args, logs + "sim.log");

  // the observer's readers must see the sim's writers before the loop starts
  ASSERT_TRUE(states.waitForWriters(1, 30s)) << passid::cli::fileTail(logs + "sim.log", 20);
  ASSERT_TRUE(commands.waitForWriters(1, 60s))
      << passid::cli::fileTail(logs + "controller.log", 20);
  std::this_thread::sleep_for(300ms);
  pm::Event r;
  r.source("test");
  r.kind("ready");
  ASSERT_TRUE(ready.write(r));

  const auto wall0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(sim.waitFor(120s)) << passid::cli::fileTail(logs + "sim.log", 20);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  EXPECT_EQ(sim.exitCode(), 0) << passid::cli::fileTail(logs + "sim.log", 20);
  std::this_thread::sleep_for(300ms);  // the last samples in flight
  EXPECT_TRUE(controller.stop(5s)) << "the controller did not stop on SIGINT";
  EXPECT_TRUE(planner.stop(5s));
  EXPECT_EQ(controller.exitCode(), 0) << passid::cli::fileTail(logs + "controller.log", 20);

  std::lock_guard<std::mutex> l(seen.m);
  // 5 s at 1 kHz: states 0..5000, commands for 0..4999 (the last state ends the run). The
  // observer's own readers (keep-last 64) can lose a burst on a loaded machine: what it missed
  // is counted and printed, never taken for a missing command; more than 1 % is a defect.
  ASSERT_FALSE(seen.states.empty());
  EXPECT_EQ(*seen.states.rbegin(), 5000u);
  EXPECT_NEAR(seen.last_t, 5.0, 1e-9);
  const std::size_t states_missed = 5001 - seen.states.size();
  std::size_t commands_missed = 0;
  for (uint64_t k = 0; k < 5000; ++k) {
    auto it = seen.commands_per_seq.find(k);
    if (it == seen.commands_per_seq.end()) {
      ++commands_missed;
      continue;
    }
    ASSERT_EQ(it->second, 1) << "state " << k << " got " << it->second << " commands";
  }
  EXPECT_LE(states_missed, 50u);
  EXPECT_LE(commands_missed, 50u);
  if (states_missed + commands_missed > 0)
    std::cout << "note: the observer lost " << states_missed << " states and " << commands_missed
              << " commands\n";
  // best-effort 1 kHz topics: a command may be re-sent for a re-sent state, never recomputed
  EXPECT_EQ(seen.resent_different, 0);
  EXPECT_GT(seen.min_base_height, 0.9) << "TALOS sagged or fell";
  for (const auto& e : seen.events) {
    EXPECT_NE(e, "sim:deadline_missed");
    EXPECT_NE(e, "sim:fell");
  }
  std::cout << "lockstep: 5 s of sim time in " << wall << " s wall (real-time factor " << 5.0 / wall
            << ")\n";
}
