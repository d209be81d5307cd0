// When the tank runs dry (issue: valves without chattering, balance that survives beta = 0,
// recovery): the force scenario at both timings and the walk with the paper's own tank, on the
// Bullet plant in one process, read from the run's summary (valve reversals, beta, recovery,
// CoM height) and the monitor's checks of the plant's energy.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "passid/inprocess/run_inprocess.hpp"

namespace passid::inprocess {
namespace {

run_analysis::RunResult run(const std::string& file, const std::vector<std::string>& sets = {}) {
  const scenario::Scenario s =
      scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/" + file, sets);
  run_analysis::RunResult r = runInProcess(s);
  std::cout << file << ":\n" << run_analysis::describe(r.summary);
  if (const char* prefix = std::getenv("PASSID_SCENARIO_CSV"))
    run_analysis::writeCsv(std::string(prefix) + "_" + s.name + ".csv", r.samples);
  return r;
}

void expectPassive(const run_analysis::RunSummary& s) {
  EXPECT_EQ(s.independent_violations, 0) << "margin min " << s.independent_margin_min;
  EXPECT_EQ(s.balance_violations, 0) << "storage - E_min min " << s.storage_floor_min;
}

/// walk_20cm_paper_tank.yaml at walk_20cm.yaml's gait (1.2 s single, 0.2 s double support) and
/// the paper's constant threshold (eq. 28): the walk the paper's tank cannot pay.
std::vector<std::string> withFastGait(std::vector<std::string> sets) {
  for (const char* s : {"planner.walk.single_support=1.2", "planner.walk.double_support=0.2",
                        "planner.walk.com_segment=0.1", "controller.tank.power_limit=constant"})
    sets.push_back(s);
  return sets;
}

// The paper's Sec. VII problem, measured: at walk_20cm.yaml's gait, with its own tank (5 J, P_low
// -1 W) the first lift-off empties the tank, beta gamma falls to about 0 while the plan runs on,
// and TALOS falls (at 4.0 s). With the plan paced by beta gamma (controller.pacing) the plan waits
// for the tank: the robot stands, passive by the monitor's independent check, while the plan's time
// lags. The walk itself is not reached this way: the tank does not refill while the plan waits, the
// swing foot, late, scuffs the ground, and the impacts' sampled-loop debts (up to 0.75 J in a step,
// against the 0.15 J reserve) take the tank below E_min at 5.4 s, which the independent check
// flags; the paced robot falls at 6.0 s (issue "When the tank runs dry"). The run is cut at 5 s.
TEST(TankDegradation, PacingHoldsThePlanWhileThePapersTankIsDry) {
  const run_analysis::RunResult unpaced = run(
      "walk_20cm_paper_tank.yaml", withFastGait({"duration=5", "controller.pacing.enabled=false"}));
  EXPECT_TRUE(unpaced.summary.fell) << "the paper's tank no longer stalls the swing: see the "
                                       "walk acceptance of the tank-degradation issue";
  EXPECT_LT(unpaced.summary.fall_time, 4.5);
  ASSERT_FALSE(unpaced.samples.plan_time.empty());
  EXPECT_DOUBLE_EQ(unpaced.samples.plan_time.back(), unpaced.samples.t.back());

  const run_analysis::RunResult paced =
      run("walk_20cm_paper_tank.yaml", withFastGait({"duration=5", "controller.pacing.enabled=true",
                                                     "controller.pacing.time_constant=0.05"}));
  const run_analysis::RunSummary& s = paced.summary;
  EXPECT_FALSE(s.fell) << s.fall_reason << " at " << s.fall_time;
  expectPassive(s);
  ASSERT_FALSE(paced.samples.plan_time.empty());
  const double lag = paced.samples.t.back() - paced.samples.plan_time.back();
  std::cout << "plan time " << paced.samples.plan_time.back() << " s at " << paced.samples.t.back()
            << " s; beta at 0 for " << s.beta_zero_time << " s\n";
  EXPECT_GT(lag, 1.0) << "the plan did not wait for the tank";
}

// walk_20cm_paper_tank.yaml's slower gait with the paper's constant threshold (eq. 28): the
// walk's swing asks the tank for more than P_low = -1 W, gamma closes, the tracking errors grow,
// beta reaches 0 and TALOS falls (at 5.2 s). The scenario's threshold that follows the
// references (tank.power_limit: reference) walks the metre (WalkScenarioRun.ThePapersTank...,
// over DDS); here its first 6 s stay up with beta at 1.
TEST(TankDegradation, OnThePapersTankTheConstantThresholdStallsTheWalkTheReferenceOneDoesNot) {
  const run_analysis::RunResult constant =
      run("walk_20cm_paper_tank.yaml", {"duration=6", "controller.tank.power_limit=constant"});
  EXPECT_TRUE(constant.summary.fell);
  EXPECT_LT(constant.summary.beta_min, 1e-3);
  const run_analysis::RunResult reference = run("walk_20cm_paper_tank.yaml", {"duration=6"});
  EXPECT_FALSE(reference.summary.fell) << reference.summary.fall_reason;
  EXPECT_GT(reference.summary.beta_min, 0.99);
  expectPassive(reference.summary);
}

// The paper's own valves and tasks (tank.valve_reopen_time 0: the valves follow every cycle;
// balance_damping 0: the tasks scaled by beta gamma alone) on the default force run: still
// passive by the independent check, but the removal drains the tank (beta drops), which the
// balance layer and the valve dynamics of the default configuration prevent (beta stays at 1).
TEST(TankDegradation, ThePapersValvesWithoutTheBalanceLayerDrainTheTank) {
  scenario::Scenario sc =
      scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml");
  sc.controller.set("balance_damping", 0.0);
  config::Node tank = sc.controller["tank"];
  tank.set("valve_reopen_time", 0.0);
  sc.controller.set("tank", tank);
  const run_analysis::RunSummary s = runInProcess(sc).summary;
  std::cout << "the paper's valves, no balance layer:\n" << run_analysis::describe(s);
  EXPECT_FALSE(s.fell) << s.fall_reason << " at " << s.fall_time;
  expectPassive(s);
  EXPECT_LT(s.beta_min, 0.5) << "the modes changed nothing";

  const run_analysis::RunSummary d =
      run("force_contact.yaml").summary;  // the default: D = 100 1/s, valves reopen in 0.5 s
  expectPassive(d);
  EXPECT_GT(d.beta_min, 0.9);
  EXPECT_LT(d.valve_reversals_per_s, s.valve_reversals_per_s);
}

}  // namespace
}  // namespace passid::inprocess
