// The force-contact scenario of Sec. VI-A on the Bullet plant: passive (acceptance), classic
// (recorded only) and a planned release of the hand contact.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "passid/inprocess/run_inprocess.hpp"

namespace passid::inprocess {
namespace {

std::string scenarioFile() {
  return std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
}

void maybeWriteCsv(const run_analysis::RunResult& r, const std::string& tag) {
  if (const char* prefix = std::getenv("PASSID_SCENARIO_CSV"))
    run_analysis::writeCsv(std::string(prefix) + "_" + tag + ".csv", r.samples);
}

bool allFinite(const run_analysis::RunSamples& r) {
  for (std::size_t k = 0; k < r.size(); ++k)
    if (!std::isfinite(r.e_tank[k]) || !std::isfinite(r.force_measured[k]) ||
        !std::isfinite(r.base_height[k]) || !std::isfinite(r.h_dot[k]))
      return false;
  return true;
}

// Acceptance: no fall through 45 s, 30 N plateau tracked within 2 N RMS, the tank within its
// bounds, Hdot <= -v^T N^T tau at every cycle, the independent check (the energy the plant
// received against the declared storage) never violated, the loss detected after the removal.
TEST(ForceScenario, PassiveStandsTracksTheForceAndDetectsTheLoss) {
  const scenario::Scenario s = scenario::loadScenario(scenarioFile(), {"controller.mode=passive"});
  const run_analysis::RunResult r = runInProcess(s);
  const run_analysis::RunSummary& sum = r.summary;
  std::cout << run_analysis::describe(sum);
  maybeWriteCsv(r, "passive");

  EXPECT_EQ(sum.cycles, 45000);
  EXPECT_FALSE(sum.fell) << sum.fall_reason << " at " << sum.fall_time;
  EXPECT_GT(sum.min_base_height, s.monitor.fall_height);
  EXPECT_GE(sum.force_rms_10n, 0.0);
  EXPECT_LE(sum.force_rms_10n, 2.0);
  EXPECT_GE(sum.force_rms_30n, 0.0);
  EXPECT_LE(sum.force_rms_30n, 2.0);
  const double e_min = s.controller["tank"]["e_min"].number();
  const double e_max = s.controller["tank"]["e_max"].number();
  EXPECT_GE(sum.tank_min, e_min - 1e-9);
  EXPECT_LE(sum.tank_max, e_max + 1e-9);
  EXPECT_EQ(sum.consistency_violations, 0) << "worst excess " << sum.worst_rate_excess << " W";
  EXPECT_EQ(sum.independent_violations, 0) << "margin min " << sum.independent_margin_min;
  EXPECT_EQ(sum.independent_checked, sum.cycles);
  EXPECT_EQ(sum.balance_violations, 0) << "storage - E_min min " << sum.storage_floor_min;
  EXPECT_GE(sum.storage_min, 0.0);
  EXPECT_EQ(sum.fallbacks, 0);
  EXPECT_EQ(sum.bad_states, 0);
  ASSERT_GE(sum.contact_loss_time, 0.0) << "the contact loss was never detected";
  EXPECT_GT(sum.contact_loss_detect_delay, 0.0);
  EXPECT_LT(sum.contact_loss_detect_delay, 1.0);
  EXPECT_LE(sum.valve_reversals_per_s, 2.0);  // no chatter after the removal
  EXPECT_GE(sum.recovery_time, 0.0);
  EXPECT_LE(sum.recovery_time, 3.0);
}

// The paper's robot falls without the tank and the passivity constraint. Here: recorded and
// printed only (2.2 s after the removal), with finite values.
TEST(ForceScenario, ClassicIsRecorded) {
  const scenario::Scenario s =
      scenario::loadScenario(scenarioFile(), {"controller.mode=classic", "duration=34.5"});
  const run_analysis::RunResult r = runInProcess(s);
  std::cout << run_analysis::describe(r.summary);
  maybeWriteCsv(r, "classic");
  EXPECT_GT(r.summary.cycles, 0);
  EXPECT_TRUE(allFinite(r.samples));
}

// force_contact_hw.yaml: the hardware profile (delay, torque lag, joint friction, encoders,
// noise), the base estimated, the balance layer's damping for the actuator chain. Passive: no
// fall, the 30 N plateau within 3 N RMS, not one independent violation; classic: recorded.
TEST(ForceScenario, OnTheHardwareProfileThePassiveControllerStaysPassive) {
  const std::string file = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact_hw.yaml";
  const scenario::Scenario s = scenario::loadScenario(file);
  EXPECT_DOUBLE_EQ(s.controller["balance_damping"].number(), 10.0);  // merged into the file's
  const run_analysis::RunResult r = runInProcess(s);
  std::cout << run_analysis::describe(r.summary);
  maybeWriteCsv(r, "hw_passive");
  EXPECT_FALSE(r.summary.fell) << r.summary.fall_reason;
  EXPECT_GE(r.summary.force_rms_30n, 0.0);
  EXPECT_LE(r.summary.force_rms_30n, 3.0);
  EXPECT_EQ(r.summary.independent_violations, 0);
  EXPECT_GT(r.summary.base_position_error_rms, 0.0);  // estimated against the ground truth
  EXPECT_LT(r.summary.base_position_error_rms, 0.01);
  const run_analysis::RunResult c =
      runInProcess(scenario::loadScenario(file, {"controller.mode=classic"}));
  std::cout << run_analysis::describe(c.summary);
  EXPECT_GT(c.summary.independent_violations, 0);  // the classic one, beside it, is not passive
}

// A planned release (no block removal): from 12 s under 10 N the force reference and the hand
// contact's normal-force bound ramp to 0 over 0.5 s; then the force task goes off and the hand
// task lifts the tool 2 cm off the block.
TEST(ForceScenario, PlannedReleaseRampsTheContactForceDown) {
  scenario::Scenario s =
      scenario::loadScenario(scenarioFile(), {"duration=15.0", "sim.bodies.0.remove_at=100.0"});
  config::Node timeline = s.planner["timeline"];
  for (const char* phase :
       {"{at: 12.0, do: force_ramp, duration: 0.5, to: 0.0}",
        "{at: 12.0, do: remove_contact, name: hand, duration: 0.5}",
        "{at: 12.5, do: deactivate_force_task, name: hand_force}",
        "{at: 12.5, do: activate_task, name: hand_motion}",
        "{at: 12.5, do: hand_move, duration: 1.5, above_target: 0.02, orientation: keep}"})
    timeline.push(config::Node::parse(phase, "test"));
  const run_analysis::RunResult r = runInProcess(s);
  std::cout << run_analysis::describe(r.summary);
  maybeWriteCsv(r, "release");
  EXPECT_FALSE(r.summary.fell);
  EXPECT_EQ(r.summary.consistency_violations, 0);
  EXPECT_EQ(r.summary.independent_violations, 0);
  EXPECT_LT(r.summary.contact_loss_time, 0.0) << "a planned release is not a loss";
  const run_analysis::RunSamples& rec = r.samples;
  // Mean raw force before; peaks of the filtered force (the raw reading has single-step spikes
  // of a few N from Bullet's contact solver).
  double before = 0.0, ramp = 0.0, lift = 0.0, after = 0.0;
  int n_before = 0;
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const double t = rec.t[k], f = std::abs(rec.force_filtered[k]);
    if (t > 11.5 && t < 12.0) {
      before += rec.force_measured[k];
      ++n_before;
    }
    if (t > 12.0 && t < 12.5) ramp = std::max(ramp, f);
    if (t > 12.5 && t < 14.0) lift = std::max(lift, f);
    if (t > 14.5) after = std::max(after, std::abs(rec.force_measured[k]));
  }
  before /= std::max(1, n_before);
  std::cout << "release: mean force before " << before << " N, peak during the ramp " << ramp
            << " N, during the lift " << lift << " N, after it " << after << " N\n";
  EXPECT_NEAR(before, 10.0, 1.0);
  EXPECT_LT(ramp, 12.0);
  EXPECT_LT(lift, 15.0);
  EXPECT_LT(after, 0.5);
}

}  // namespace
}  // namespace passid::inprocess
