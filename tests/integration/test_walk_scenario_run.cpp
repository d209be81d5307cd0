// Issue #8: `passid run` of the walks in lockstep over DDS on the Bullet plant: the 20 cm step
// walk (>= 0.95 m, no fall, CoM RMS <= 3 cm, no passivity violation) and the step onto the
// 5 cm platform whose height the planner reads from an OctoMap.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "integration_util.hpp"
#include "passid/cli/child_process.hpp"

namespace {
using passid::itest::expectPassive;

/// Runs `passid run <scenario>` into a fresh folder; the summary, or a failure with the logs.
nlohmann::json runScenario(const std::string& scenario, int domain, const std::string& out) {
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(PASSID_SERVICES_DIR) + "/passid run " + PASSID_CONFIG_DIR +
                          "/scenarios/" + scenario + " --quiet --domain " + std::to_string(domain) +
                          " --out " + out + " > " + out + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  std::string logs;
  for (const char* name : {"sim", "controller", "planner", "monitor"})
    logs += std::string("--- ") + name + ".log\n" +
            passid::cli::fileTail(out + "/logs/" + name + ".log", 8) + "\n";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << cmd << "\n"
      << passid::cli::fileTail(out + ".log", 12) << "\n"
      << logs;
  std::ifstream in(out + "/summary.json");
  EXPECT_TRUE(in.good()) << out << "/summary.json\n" << logs;
  nlohmann::json s;
  if (in.good()) in >> s;
  return s;
}

/// The walks' acceptance read from a run's summary: no fall, >= 0.95 m, CoM RMS <= 3 cm, passive.
void expectWalkAccepted(const nlohmann::json& s) {
  EXPECT_FALSE(s["fell"].get<bool>());
  EXPECT_GE(s["distance_x"].get<double>(), 0.95);
  EXPECT_LE(s["com_rms"].get<double>(), 0.03);
  expectPassive(s);
}

TEST(WalkScenarioRun, PassiveWalksOneMetreOverDds) {
  const std::string out = ::testing::TempDir() + "/passid_walk_scenario_run";
  const nlohmann::json s = runScenario("walk_20cm.yaml", 201, out);
  ASSERT_TRUE(s.is_object());
  EXPECT_TRUE(s["walk"].get<bool>());
  expectWalkAccepted(s);
  EXPECT_LE(s["feet_rms"].get<double>(), 0.03);
  EXPECT_EQ(s["fallbacks"].get<int>(), 0);
  EXPECT_GE(s["beta_zero_time"].get<double>(), 0.0);
  EXPECT_GT(s["real_time_factor"].get<double>(), 0.0);
  EXPECT_TRUE(s["commands_per_state"]["ok"].get<bool>()) << s["commands_per_state"].dump() << "\n"
                                                         << s["topics"].dump(1);
  for (const char* plot : {"tank.png", "base_com.png", "feet.png", "footprints.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/plots/" + plot)) << plot;
  std::cout << "walk: " << s["distance_x"] << " m, CoM RMS " << s["com_rms"] << " m, feet RMS "
            << s["feet_rms"] << " m, beta at 0 " << s["beta_zero_time"] << " s, real-time factor "
            << s["real_time_factor"] << "\n";
}

// The issue "When the tank runs dry": the walk on the paper's own tank (E_init = E_max = 5 J,
// P_low -1 W) with the threshold that follows the references, at walk_20cm_paper_tank.yaml's
// slower gait: the metre, no fall, passive by the monitor's independent check, beta never at 0.
TEST(WalkScenarioRun, ThePapersTankWalksOneMetreOverDds) {
  const std::string out = ::testing::TempDir() + "/passid_walk_paper_tank_run";
  const nlohmann::json s = runScenario("walk_20cm_paper_tank.yaml", 203, out);
  ASSERT_TRUE(s.is_object());
  expectWalkAccepted(s);
  EXPECT_LE(s["tank_max"].get<double>(), 5.0 + 1e-9);
  EXPECT_EQ(s["beta_zero_time"].get<double>(), 0.0);
  EXPECT_GT(s["beta_min"].get<double>(), 0.5);
  std::cout << "paper tank walk: " << s["distance_x"] << " m, CoM RMS " << s["com_rms"]
            << " m, tank [" << s["tank_min"] << ", " << s["tank_max"] << "] J, beta min "
            << s["beta_min"] << ", valves " << s["valve_reversals_per_s"] << "/s\n";
}

TEST(WalkScenarioRun, StepsOntoThePlatformOverDds) {
  const std::string out = ::testing::TempDir() + "/passid_walk_platform_run";
  const nlohmann::json s = runScenario("walk_platform.yaml", 202, out);
  ASSERT_TRUE(s.is_object());
  expectWalkAccepted(s);
  // the base ends 5 cm higher than it started: both feet are on the platform
  std::ifstream csv(out + "/topics/robot_state.csv");
  std::string header, line, last, first;
  std::getline(csv, header);
  std::getline(csv, first);
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  auto column = [&](const std::string& row, const std::string& name) {
    std::size_t index = 0, pos = 0;
    for (std::size_t a = 0; a < header.size(); ++index) {
      const std::size_t b = std::min(header.find(',', a), header.size());
      if (header.substr(a, b - a) == name) break;
      a = b + 1;
    }
    for (std::size_t i = 0; i < index; ++i) pos = row.find(',', pos) + 1;
    return std::stod(row.substr(pos, row.find(',', pos) - pos));
  };
  ASSERT_FALSE(last.empty());
  EXPECT_NEAR(column(last, "base_pz") - column(first, "base_pz"), 0.05, 0.01);
  std::cout << "platform: " << s["distance_x"] << " m, base up "
            << column(last, "base_pz") - column(first, "base_pz") << " m, CoM RMS " << s["com_rms"]
            << " m\n";
}

}  // namespace
