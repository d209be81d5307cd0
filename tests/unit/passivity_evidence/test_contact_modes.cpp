// Hard contacts (eq. 8, 41): in contact_mode constraint the support contacts are equalities
// J_c a = -Jdot_c v, never scaled; the force scenario and the walk run without a fall, passive
// by the monitor's checks, with the contact-acceleration residual of the QP below 1e-8.
#include <gtest/gtest.h>

#include <iostream>

#include "passid/inprocess/run_inprocess.hpp"

namespace passid::inprocess {
namespace {

run_analysis::RunSummary run(const std::string& file, std::vector<std::string> sets) {
  sets.push_back("controller.contact_mode=constraint");
  const run_analysis::RunResult r =
      runInProcess(scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/" + file, sets));
  for (std::size_t k = 0; k < r.samples.size(); ++k)
    if (r.samples.status[k] != 0) {
      std::cout << "fallback at t = " << r.samples.t[k] << " s\n";
      // The first contact step of the plant sets the ankles moving (0.75 rad/s at
      // leg_right_6 after 1 ms) while eq. 8 holds the feet's velocity: that one cycle the
      // passivity rows cannot be met and the passive fallback takes it.
      EXPECT_LT(r.samples.t[k], 0.01) << "a fallback after the start";
    }
  std::cout << file << ", constraint mode:\n"
            << run_analysis::describe(r.summary) << "contact residual max "
            << r.summary.contact_residual_max << "\n";
  return r.summary;
}

void expectHardAndPassive(const run_analysis::RunSummary& s) {
  EXPECT_FALSE(s.fell) << s.fall_reason << " at " << s.fall_time;
  EXPECT_LT(s.contact_residual_max, 1e-8);
  EXPECT_LE(s.fallbacks, 1);
  EXPECT_EQ(s.independent_violations, 0) << "margin min " << s.independent_margin_min;
  EXPECT_EQ(s.balance_violations, 0) << "storage - E_min min " << s.storage_floor_min;
}

TEST(ContactModes, ConstraintModeRunsTheForceScenario) {
  const run_analysis::RunSummary s = run("force_contact.yaml", {"controller.mode=passive"});
  expectHardAndPassive(s);
  EXPECT_LE(s.force_rms_30n, 2.0);
}

TEST(ContactModes, ConstraintModeWalks) {
  const run_analysis::RunSummary s = run("walk_20cm.yaml", {});
  expectHardAndPassive(s);
  EXPECT_GE(s.distance_x, 0.95);
}

}  // namespace
}  // namespace passid::inprocess
