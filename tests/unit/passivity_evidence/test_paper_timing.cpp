// The paper's experiment (Sec. VI-A) with its timing: the contact loss acted on about 2 s after
// the block's removal (config/scenarios/force_contact_paper.yaml), the force task pushing into
// nothing meanwhile. Passive: no fall, passive by the monitor's checks of the plant's energy.
// Classic: reported (the paper's falls; ours is printed with where the hand went).
#include <gtest/gtest.h>

#include <iostream>

#include "passid/inprocess/run_inprocess.hpp"

namespace passid::inprocess {
namespace {

run_analysis::RunResult run(const char* mode) {
  const scenario::Scenario s =
      scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact_paper.yaml",
                             {std::string("controller.mode=") + mode});
  run_analysis::RunResult r = runInProcess(s);
  std::cout << mode << ", the paper's timing:\n" << run_analysis::describe(r.summary);
  return r;
}

TEST(PaperTiming, PassiveStaysUpAndPassive) {
  const run_analysis::RunResult r = run("passive");
  const run_analysis::RunSummary& s = r.summary;
  EXPECT_FALSE(s.fell) << s.fall_reason << " at " << s.fall_time;
  ASSERT_GE(s.contact_loss_time, 0.0);
  EXPECT_GT(s.contact_loss_detect_delay, 1.5);  // acted on about 2 s after the removal
  EXPECT_EQ(s.independent_violations, 0) << "margin min " << s.independent_margin_min;
  EXPECT_EQ(s.balance_violations, 0) << "storage - E_min min " << s.storage_floor_min;
  EXPECT_GE(s.storage_min, 0.0);
  // The valves reopen no faster than tank.valve_reopen_time: no chatter (Fig. 5's oscillation).
  EXPECT_LE(s.valve_reversals_per_s, 2.0);
  // The balance layer holds TALOS while the force task pushes into nothing, and it comes back.
  EXPECT_LE(s.com_drop_max, 0.03);
  EXPECT_GE(s.recovery_time, 0.0) << "never back within 1 cm with beta >= 0.9";
  EXPECT_LE(s.recovery_time, 3.0);
}

TEST(PaperTiming, ClassicIsReported) {
  const run_analysis::RunResult r = run("classic");
  const run_analysis::RunSummary& s = r.summary;
  EXPECT_GT(s.cycles, 0);
  EXPECT_GT(s.independent_checked, 0);
  // where the hand went: the lowest tool height after the removal
  double lowest = 1e9;
  for (std::size_t k = 0; k < r.samples.size(); ++k)
    if (r.samples.t[k] > 32.3) lowest = std::min(lowest, r.samples.tool_position[k].z());
  std::cout << "classic: fell " << s.fell << ", min base height " << s.min_base_height
            << " m, lowest tool height after the removal " << lowest << " m\n";
}

}  // namespace
}  // namespace passid::inprocess
