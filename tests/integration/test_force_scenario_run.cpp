// `passid run --compare` of the force-contact scenario, both variants in lockstep over DDS with
// the Bullet plant: the default timing (the passive acceptance, the real-time factor) and the
// paper's timing (the loss acted on 2 s late: passive, held and recovered; classic flagged).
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

/// The service logs of one variant's run folder (for a failure message).
std::string serviceLogs(const std::string& dir) {
  std::string logs;
  for (const char* name : {"sim", "controller", "planner", "monitor"})
    logs += std::string("--- ") + dir + "/logs/" + name + ".log\n" +
            passid::cli::fileTail(dir + "/logs/" + name + ".log", 8) + "\n";
  return logs;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  nlohmann::json j;
  in >> j;
  return j;
}

/// Runs `passid run <scenario> --compare` on `domain` into TempDir()/<name>; true when it ended
/// well (a failure is recorded with the run's and the services' logs).
bool runCompare(const std::string& scenario, int domain, const std::string& name,
                std::string& out) {
  out = ::testing::TempDir() + "/" + name;
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(PASSID_SERVICES_DIR) + "/passid run " + PASSID_CONFIG_DIR +
                          "/scenarios/" + scenario + " --compare --quiet --domain " +
                          std::to_string(domain) + " --out " + out + " > " + out + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  EXPECT_TRUE(ok) << cmd << "\nsee " << out << ".log\n"
                  << passid::cli::fileTail(out + ".log", 12) << "\n"
                  << serviceLogs(out + "/passive") << serviceLogs(out + "/classic");
  return ok;
}

}  // namespace

TEST(ForceScenarioRun, PassiveMeetsTheAcceptanceAndClassicIsReported) {
  std::string out;
  ASSERT_TRUE(runCompare("force_contact.yaml", 200, "passid_force_scenario_run", out));

  const auto passive = readJson(out + "/passive/summary.json");
  EXPECT_EQ(passive["mode"], "passive");
  EXPECT_FALSE(passive["fell"].get<bool>());
  EXPECT_GT(passive["min_base_height"].get<double>(), 0.8);
  EXPECT_LE(passive["force_rms_30n"].get<double>(), 2.0);
  EXPECT_GE(passive["tank_min"].get<double>(), 0.1 - 1e-9);
  EXPECT_LE(passive["tank_max"].get<double>(), 5.0 + 1e-9);
  expectPassive(passive);
  EXPECT_GT(passive["contact_loss_detect_delay"].get<double>(), 0.0);
  EXPECT_LT(passive["contact_loss_detect_delay"].get<double>(), 0.5);
  EXPECT_TRUE(passive["commands_per_state"]["ok"].get<bool>())
      << passive["commands_per_state"].dump() << "\n"
      << passive["topics"].dump(1);
  // Every robot_state the sim wrote (seq 0..45000) was recorded or counted as lost (a state the
  // lockstep sim sent again, its command late under load, is a repeat). The 1 kHz
  // topics are best-effort: on this 2-core machine, with other scenario tests beside it, the
  // recorder and the monitor have lost one burst of ~270 samples (0.6 %) in some runs;
  // more than 1 % is a defect.
  const auto& state_topic = passive["topics"]["robot_state"];
  EXPECT_EQ(state_topic["received"].get<int>() - state_topic["repeated"].get<int>() +
                state_topic["seq_gaps"].get<int>(),
            45001)
      << passive["topics"].dump(1);
  EXPECT_LE(passive["dropped_samples"].get<int>(), passive["samples"].get<int>() / 100)
      << passive["topics"].dump(1);
  if (passive["dropped_samples"].get<int>() != 0)
    std::cout << "note: the recorder lost " << passive["dropped_samples"] << " samples\n";
  // the real-time factor is measured (and printed), not asserted: the test's timing depends on
  // the machine's load (1.7-2.5 here when quiet, 0.8 with a build beside it)
  EXPECT_GT(passive["real_time_factor"].get<double>(), 0.0) << "no real-time factor";
  for (const char* plot : {"hand_force.png", "tank.png", "base_com.png", "passivity.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/passive/plots/" + plot)) << plot;

  const auto classic = readJson(out + "/classic/summary.json");
  EXPECT_EQ(classic["mode"], "classic");
  EXPECT_TRUE(classic.contains("fell"));
  // the classic controller is judged by the same checks against its own storage (reported)
  for (const char* key : {"independent_violations", "independent_margin_min", "balance_violations",
                          "consistency_violations", "storage_min", "lambda_kp_min_eig"})
    EXPECT_TRUE(classic.contains(key)) << key;
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
  std::cout << "passive: force RMS 30 N " << passive["force_rms_30n"] << " N, tank ["
            << passive["tank_min"] << ", " << passive["tank_max"] << "] J, real-time factor "
            << passive["real_time_factor"] << "; classic: fell " << classic["fell"] << "\n";
}

TEST(ForceScenarioRun, PapersTimingPassiveRecoversClassicIsFlagged) {
  std::string out;
  ASSERT_TRUE(runCompare("force_contact_paper.yaml", 201, "passid_force_paper_run", out));

  const auto passive = readJson(out + "/passive/summary.json");
  EXPECT_FALSE(passive["fell"].get<bool>());
  EXPECT_GT(passive["contact_loss_detect_delay"].get<double>(), 1.5);  // the paper's late response
  EXPECT_EQ(passive["independent_violations"].get<int>(), 0);
  EXPECT_EQ(passive["balance_violations"].get<int>(), 0);
  EXPECT_LE(passive["valve_reversals_per_s"].get<double>(), 2.0);
  EXPECT_LE(passive["com_drop_max"].get<double>(), 0.03);
  ASSERT_FALSE(passive["recovery_time"].is_null()) << "never back at its references";
  EXPECT_LE(passive["recovery_time"].get<double>(), 3.0);

  // The classic controller delivers more than any storage it could declare: the monitor's
  // independent check, fed by the plant's states, flags it.
  const auto classic = readJson(out + "/classic/summary.json");
  EXPECT_GT(classic["independent_violations"].get<int>(), 0);
  std::cout << "paper's timing, passive: CoM drop " << passive["com_drop_max"] << " m, recovery "
            << passive["recovery_time"] << " s, reversals " << passive["valve_reversals_per_s"]
            << "/s; classic: independent violations " << classic["independent_violations"]
            << ", fell " << classic["fell"] << "\n";
}
