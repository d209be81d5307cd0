// The port settlement books the torque the plant applied (its joint torque sensors): under an
// actuator delay and lag the ledger then matches the energy the plant received, which the
// monitor's balance check measures independently; booking the commands does not.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "passid/inprocess/run_inprocess.hpp"

namespace passid::inprocess {
namespace {

run_analysis::RunSummary run(const std::string& port_torque) {
  const scenario::Scenario s =
      scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml",
                             {"sim.actuators.delay_steps=3", "sim.actuators.time_constant=0.005",
                              "controller.port_torque=" + port_torque, "duration=20"});
  const run_analysis::RunResult r = runInProcess(s);
  std::cout << port_torque << ":\n" << run_analysis::describe(r.summary);
  return r.summary;
}

TEST(PortTorque, TheMeasuredTorqueKeepsTheLedgerExactUnderAnActuatorDelay) {
  const run_analysis::RunSummary measured = run("measured"), commanded = run("commanded");
  EXPECT_FALSE(measured.fell);
  EXPECT_EQ(measured.balance_violations, 0) << "balance max " << measured.balance_max;
  EXPECT_EQ(measured.independent_violations, 0);
  // the commands reach the joints 3 ms late: the ledger that books them is wrong by up to
  // tenths of a joule, which the balance check sees
  EXPECT_GT(commanded.balance_violations, 0);
  EXPECT_GT(commanded.balance_max, 0.01);
}

}  // namespace
}  // namespace passid::inprocess
