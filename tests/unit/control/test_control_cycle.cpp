// control::ControlCycle on the Bullet plant: built from the robot description and a received
// plan; a plan adopted between cycles (its tank budget applied), a plan that does not fit
// refused, an unusable state held (BadState), a first state away from initial_q rebuilt.
#include <gtest/gtest.h>

#include <cmath>

#include "passid/control/control_cycle.hpp"
#include "passid/inprocess/run_inprocess.hpp"
#include "passid/planning/scenario_plan.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"

namespace passid::control {
namespace {

const std::string kForce = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";

/// The plant as a port that counts what it is asked.
class CountingPort : public PlantPort {
 public:
  explicit CountingPort(sim_bridge::Plant& plant) : plant_(plant) {}
  void read(PlantState& s) override {
    s.t = plant_.time();
    inprocess::readControllerState(plant_, s.q, s.v);
    s.wrist_wrench.setZero();
    s.valid = valid;
    ++reads;
  }
  void write(const wbc::ControllerOutput& out) override {
    last_tau = out.tau;
    last_status = out.status;
    ++writes;
    plant_.step(out.tau);
  }
  bool valid = true;
  int reads = 0, writes = 0;
  Eigen::VectorXd last_tau;
  wbc::StepStatus last_status = wbc::StepStatus::Ok;

 private:
  sim_bridge::Plant& plant_;
};

bool hasEvent(const std::vector<ControlCycle::Event>& events, const std::string& kind) {
  for (const auto& e : events)
    if (e.kind == kind) return true;
  return false;
}

TEST(ControlCycle, ReadsUpdatesWritesAndHoldsTheTorqueOnABadState) {
  const scenario::Scenario s = scenario::loadScenario(kForce);
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  inprocess::Prepared p = inprocess::prepare(s, plant);
  ControlCycle& cycle = *p.cycle;
  EXPECT_EQ(cycle.planId(), 1u);
  EXPECT_FALSE(cycle.tankBudget().has_value());  // no designed tank: the configured one
  CountingPort port(plant);
  for (int k = 0; k < 50; ++k) ASSERT_EQ(cycle.cycle(port).status, wbc::StepStatus::Ok);
  EXPECT_EQ(port.reads, 50);
  EXPECT_EQ(port.writes, 50);
  EXPECT_EQ(cycle.cycles(), 50);
  const Eigen::VectorXd held = port.last_tau;
  port.valid = false;
  EXPECT_EQ(cycle.cycle(port).status, wbc::StepStatus::BadState);
  EXPECT_EQ(port.last_tau, held);  // the last good torque
  port.valid = true;
  EXPECT_EQ(cycle.cycle(port).status, wbc::StepStatus::Ok);
}

TEST(ControlCycle, AdoptsAPlanBetweenCyclesWithItsTankAndRefusesOneThatDoesNotFit) {
  const scenario::Scenario s = scenario::loadScenario(kForce);
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  inprocess::Prepared p = inprocess::prepare(s, plant);
  ControlCycle& cycle = *p.cycle;
  CountingPort port(plant);
  for (int k = 0; k < 5; ++k) cycle.cycle(port);

  wbc::Plan bad;
  bad.id = 7;
  bad.timeline.add(wbc::constant("no_such_task", 0.0, Eigen::VectorXd::Zero(3)));
  cycle.receive(bad);
  cycle.cycle(port);
  auto events = cycle.takeEvents();
  EXPECT_TRUE(hasEvent(events, "plan_rejected"));
  EXPECT_EQ(cycle.planId(), 1u);  // the plan in force stays

  planning::ScenarioPlan again = planning::planScenario(s, cycle.model(), plant.q(), 8);
  again.plan.tank = wbc::TankBudget{6.0, 6.0, -2.0};
  cycle.receive(again.plan);
  cycle.cycle(port);
  events = cycle.takeEvents();
  EXPECT_TRUE(hasEvent(events, "plan_adopted"));
  EXPECT_EQ(cycle.planId(), 8u);
  EXPECT_DOUBLE_EQ(cycle.controller().tank().parameters().e_max, 6.0);
  EXPECT_DOUBLE_EQ(cycle.controller().tank().parameters().p_low, -2.0);
}

TEST(ControlCycle, AFirstStateAwayFromTheInitialConfigurationRebuildsThere) {
  const scenario::Scenario s = scenario::loadScenario(kForce);
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  inprocess::Prepared p = inprocess::prepare(s, plant);
  ControlCycle& cycle = *p.cycle;
  PlantState& st = cycle.state();
  st.t = 0.0;
  inprocess::readControllerState(plant, st.q, st.v);
  st.q[7] += 0.05;  // a joint moved: started in mid-run
  cycle.update(st);
  EXPECT_TRUE(hasEvent(cycle.takeEvents(), "rebuilt"));
}

}  // namespace
}  // namespace passid::control
