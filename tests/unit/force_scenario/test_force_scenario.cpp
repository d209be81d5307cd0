// The force-contact scenario of Sec. VI-A on the Bullet plant, passive and classic.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "passid/planner_bridge/run_inprocess.hpp"

namespace passid::planner_bridge {
namespace {

std::string scenarioFile() {
  return std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
}

TEST(ForceScenario, Passive) {
  const Scenario s = loadScenario(scenarioFile(), {"controller.mode=passive"});
  const RunResult r = runInProcess(s);
  std::cout << describe(r.summary);
  if (const char* csv = std::getenv("PASSID_SCENARIO_CSV"))
    writeCsv(std::string(csv) + "_passive.csv", r.samples);
  EXPECT_FALSE(r.summary.fell);
}

}  // namespace
}  // namespace passid::planner_bridge
