// Mutation tests of the passivity evidence: each defect injected into the controller (after
// its ledger, so that its own figures do not show it) must be flagged by the monitor's
// independent check (the energy the plant received against the declared storage) in the
// force scenario; the unmutated passive controller never is (test_force_scenario). A wrong S
// shows only where the storage matters against the tank's floor: in the paper's timing, whose
// late response drains the tank while the springs hold energy (the default timing now keeps
// beta at 1 and the tank above 2 J, where S's sign changes nothing the plant receives).
#include <gtest/gtest.h>

#include <iostream>

#include "passid/inprocess/run_inprocess.hpp"

namespace passid::inprocess {
namespace {

run_analysis::RunSummary runMutant(const wbc::FaultInjection& fault, const char* name,
                                   const char* file = "force_contact.yaml") {
  const scenario::Scenario s = scenario::loadScenario(
      std::string(PASSID_CONFIG_DIR) + "/scenarios/" + file, {"controller.mode=passive"});
  const run_analysis::RunResult r = runInProcess(s, fault);
  std::cout << name << ":\n"
            << run_analysis::describe(r.summary) << "first independent violation at "
            << r.summary.independent_first_violation << " s\n";
  return r.summary;
}

// Flagged by the monitor's checks of the plant's energy: the bound W <= H(0) - E_min, or the
// balance of W against the declared storage (which also holds it above E_min).
void expectFlagged(const run_analysis::RunSummary& sum) {
  EXPECT_GT(sum.independent_violations + sum.balance_violations, 0)
      << "margin min " << sum.independent_margin_min << ", balance max " << sum.balance_max;
}

TEST(PassivityMutations, None) {
  runMutant({}, "none");
}
TEST(PassivityMutations, TorqueScaledAfterTheQpIsFlagged) {
  wbc::FaultInjection f;
  f.torque_scale = 1.3;
  expectFlagged(runMutant(f, "torque x 1.3"));
}

TEST(PassivityMutations, PassivityRowsRemovedIsFlagged) {
  wbc::FaultInjection f;
  f.drop_passivity_rows = true;
  expectFlagged(runMutant(f, "no passivity rows"));
}

TEST(PassivityMutations, TankIntegrationSkippedIsFlagged) {
  wbc::FaultInjection f;
  f.skip_tank_integration = true;
  expectFlagged(runMutant(f, "tank never integrated"));
}

TEST(PassivityMutations, StorageWithTheWrongSignIsFlagged) {
  wbc::FaultInjection f;
  f.flip_storage_sign = true;
  expectFlagged(runMutant(f, "S with the wrong sign", "force_contact_paper.yaml"));
}

}  // namespace
}  // namespace passid::inprocess
