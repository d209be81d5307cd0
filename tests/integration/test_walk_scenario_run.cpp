// Issue #8: `passid run` of the 20 cm step walk in lockstep over DDS on the Bullet plant; asserts
// the walk's acceptance (>= 0.95 m, no fall, CoM RMS <= 3 cm, no passivity violation).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

TEST(WalkScenarioRun, PassiveWalksOneMetreOverDds) {
  const std::string out = ::testing::TempDir() + "/passid_walk_scenario_run";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(PASSID_SERVICES_DIR) + "/passid run " + PASSID_CONFIG_DIR +
                          "/scenarios/walk_20cm.yaml --quiet --domain 201 --out " + out + " > " +
                          out + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << cmd;
  ASSERT_EQ(WEXITSTATUS(status), 0) << "see " << out << ".log";

  std::ifstream in(out + "/summary.json");
  ASSERT_TRUE(in.good());
  nlohmann::json s;
  in >> s;
  EXPECT_TRUE(s["walk"].get<bool>());
  EXPECT_FALSE(s["fell"].get<bool>());
  EXPECT_GE(s["distance_x"].get<double>(), 0.95);
  EXPECT_LE(s["com_rms"].get<double>(), 0.03);
  EXPECT_LE(s["feet_rms"].get<double>(), 0.03);
  EXPECT_EQ(s["passivity_violations"].get<int>(), 0);
  EXPECT_EQ(s["passivity_violations_source"], "monitor.json");
  EXPECT_EQ(s["fallbacks"].get<int>(), 0);
  EXPECT_GE(s["beta_zero_time"].get<double>(), 0.0);
  EXPECT_GT(s["real_time_factor"].get<double>(), 0.0);
  EXPECT_TRUE(s["commands_per_state"]["ok"].get<bool>());
  for (const char* plot : {"tank.png", "base_com.png", "feet.png", "footprints.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/plots/" + plot)) << plot;
  std::cout << "walk: " << s["distance_x"] << " m, CoM RMS " << s["com_rms"] << " m, feet RMS "
            << s["feet_rms"] << " m, beta at 0 " << s["beta_zero_time"] << " s, real-time factor "
            << s["real_time_factor"] << "\n";
}
