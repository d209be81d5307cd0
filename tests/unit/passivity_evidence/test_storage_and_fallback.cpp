// The storage's lower bound and the fallback, on the force scenario (one process, Bullet):
// with gains that break Sec. V-A's condition the storage stays >= 0 and the monitor's checks of
// the plant's energy hold; with QP results discarded (the fallback path) they hold too.
#include <gtest/gtest.h>

#include <iostream>

#include "passid/inprocess/run_inprocess.hpp"

namespace passid::inprocess {
namespace {

scenario::Scenario forceScenario(std::vector<std::string> sets) {
  sets.push_back("controller.mode=passive");
  return scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml",
                                sets);
}

/// Sets a task's Kp in the scenario's (merged) controller configuration.
void setTaskKp(scenario::Scenario& s, const std::string& task, const std::string& yaml) {
  for (config::Node t : s.controller["tasks"].items())
    if (t["name"].text() == task) t.set("kp", config::Node::parse(yaml, "test"));
}

void expectPassive(const run_analysis::RunSummary& s) {
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_EQ(s.independent_violations, 0) << "margin min " << s.independent_margin_min;
  EXPECT_GT(s.independent_checked, 0);
  EXPECT_EQ(s.balance_violations, 0) << "storage - E_min min " << s.storage_floor_min;
  EXPECT_GE(s.storage_min, 0.0);
}

// Posture gains 10x Table II's against a CoM at a tenth: sym(Lambda Kp) far from PSD.
TEST(StorageBound, GainsThatBreakTheConditionKeepTheStorageNonNegative) {
  scenario::Scenario s = forceScenario({"duration=12.0"});
  setTaskKp(s, "com", "[5.0, 5.0, 5.0]");
  setTaskKp(s, "posture", "800.0");
  const run_analysis::RunResult r = runInProcess(s);
  std::cout << run_analysis::describe(r.summary) << "eq. 18's S min " << r.summary.storage_paper_min
            << " J\n";
  EXPECT_LT(r.summary.lambda_kp_min_eig, 0.0) << "the condition is not broken";
  expectPassive(r.summary);
}

// Every 20th QP result is discarded: 5 % of the cycles take the fallback path, the block's
// removal included.
TEST(Fallback, DiscardedQpResultsStayPassive) {
  wbc::FaultInjection f;
  f.fail_qp_every = 20;
  const run_analysis::RunResult r = runInProcess(forceScenario({"duration=34.0"}), f);
  std::cout << run_analysis::describe(r.summary);
  EXPECT_GT(r.summary.fallbacks, 1000);
  expectPassive(r.summary);
}

}  // namespace
}  // namespace passid::inprocess
