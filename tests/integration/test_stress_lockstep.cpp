// Issue #17, the stress test: the force scenario in lockstep over DDS (`passid run`: the four
// services and the recorder) with two CPU-bound busy loops beside it on the 2 cores. Nothing is
// lost: every topic's writers' sequence numbers reach the recorder without a gap, the monitor
// misses no cycle, and every state gets its one command.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "passid/cli/child_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

TEST(StressLockstep, TwoBusyLoopsBesideTheForceScenarioLoseNothing) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("passid_stress_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // two busy loops, bounded in time whatever happens to this test
  std::vector<std::unique_ptr<passid::cli::ChildProcess>> busy;
  for (int k = 0; k < 2; ++k)
    busy.push_back(std::make_unique<passid::cli::ChildProcess>(
        "busy" + std::to_string(k),
        std::vector<std::string>{"/usr/bin/timeout", "120", "/bin/sh", "-c", "while :; do :; done"},
        (dir / ("busy" + std::to_string(k) + ".log")).string()));
  const fs::path out = dir / "run";
  passid::cli::ChildProcess run(
      "passid",
      {std::string(PASSID_SERVICES_DIR) + "/passid", "run",
       std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml", "--set", "duration=10",
       "--out", out.string(), "--domain", "211", "--quiet"},
      (dir / "passid.log").string());
  ASSERT_TRUE(run.waitFor(std::chrono::seconds(110))) << "the run did not end within 110 s";
  busy.clear();  // stopped
  EXPECT_EQ(run.exitCode(), 0) << passid::cli::fileTail((dir / "passid.log").string(), 30);
  std::ifstream in(out / "summary.json");
  const json s = json::parse(in);
  EXPECT_EQ(s["end_reason"], "scenario_end");
  for (const auto& [topic, t] : s["topics"].items()) {
    EXPECT_EQ(t["lost"].get<long>(), 0) << topic << ": " << t;
    EXPECT_EQ(t["dropped"].get<long>(), 0) << topic << ": " << t;
  }
  EXPECT_EQ(s["dropped_samples"].get<long>(), 0);
  EXPECT_TRUE(s["commands_per_state"]["ok"].get<bool>()) << s["commands_per_state"];
  EXPECT_EQ(s["commands_per_state"]["lost_by_recorder"].get<long>(), 0);
  EXPECT_EQ(s["commands_per_state"]["states"].get<long>(), 10000);
  // the monitor checked every cycle (its own count of what it did not receive)
  EXPECT_EQ(s["monitor"]["missing_samples"].get<long>(), 0) << s["monitor"].dump(1);
  EXPECT_EQ(s["monitor"]["lost_states"].get<long>(), 0);
  EXPECT_EQ(s["unchecked_time"].get<double>(), 0.0);
  std::cout << "real-time factor beside two busy loops: " << s["real_time_factor"] << "\n";
  fs::remove_all(dir);
}
