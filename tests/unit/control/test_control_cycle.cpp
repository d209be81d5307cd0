// control::ControlCycle on the Bullet plant: built from the robot description and a received
// plan; a plan adopted between cycles (its tank budget applied), a plan that does not fit
// refused, an unusable state held (BadState), a first state away from initial_q rebuilt.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
    inprocess::readPlantState(plant_, s);
    if (poison_ground_truth) {  // what a controller that estimates its base must never read
      s.q.head<7>().setConstant(std::numeric_limits<double>::quiet_NaN());
      s.v.head<6>().setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    s.valid = valid;
    ++reads;
  }
  void write(const wbc::ControllerOutput& out) override {
    last_tau = out.tau;
    last_status = out.status;
    ++writes;
    plant_.step(out.tau);
  }
  bool valid = true, poison_ground_truth = false;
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
  inprocess::readPlantState(plant, st);
  st.q[7] += 0.05;  // a joint moved: started in mid-run
  cycle.update(st);
  EXPECT_TRUE(hasEvent(cycle.takeEvents(), "rebuilt"));
}

TEST(ControlCycle, AnEstimatingControllerNeverReadsTheGroundTruthBase) {
  // The ground-truth base of every state is NaN: the estimating controller (the default) runs on
  // the IMU, the encoders and the feet F/T, the one that reads the ground truth gets bad states.
  const scenario::Scenario s = scenario::loadScenario(kForce);
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  inprocess::Prepared p = inprocess::prepare(s, plant);
  ControlCycle& cycle = *p.cycle;
  ASSERT_NE(cycle.estimator(), nullptr);
  CountingPort port(plant);
  port.poison_ground_truth = true;
  CycleTelemetry tm;
  for (int k = 0; k < 2000; ++k) {  // 2 s: the hand's reach toward the wall
    const wbc::ControllerOutput& out = cycle.cycle(port);
    ASSERT_EQ(out.status, wbc::StepStatus::Ok) << "cycle " << k;
    ASSERT_TRUE(out.tau.allFinite());
    cycle.telemetry(tm);
    ASSERT_TRUE(tm.base_estimated);
    ASSERT_LT((tm.base_q.head<3>() - plant.q().head<3>()).norm(), 5e-3) << "cycle " << k;
  }
  EXPECT_FALSE(plant.fallen());
  EXPECT_EQ(cycle.estimator()->contactCount(), 2);

  const scenario::Scenario g =
      scenario::loadScenario(kForce, {"controller.state_source=ground_truth"});
  sim_bridge::Plant plant2(sim_bridge::scenarioPlantConfig(g));
  inprocess::Prepared p2 = inprocess::prepare(g, plant2);
  EXPECT_EQ(p2.cycle->estimator(), nullptr);
  CountingPort port2(plant2);
  port2.poison_ground_truth = true;
  EXPECT_EQ(p2.cycle->cycle(port2).status, wbc::StepStatus::BadState);
}

/// Preparing the force scenario with `set` fails with an error that names `needle`.
void expectPrepareNames(const std::string& set, const std::string& needle) {
  const scenario::Scenario s = scenario::loadScenario(kForce, {set});
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  try {
    inprocess::prepare(s, plant);
    FAIL() << "no error for " << set;
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(ControlCycle, TheControllerFilesEstimatorSectionReachesTheEstimator) {
  // a frame the model lacks, set from the command line into the controller file's section
  expectPrepareNames("controller.estimator.imu_frame=no_such_imu", "no_such_imu");
}

TEST(ControlCycle, AStateSourceThatIsNotAWordOfItsChoiceIsNamed) {
  expectPrepareNames("controller.state_source=imu", "state_source");
}

}  // namespace
}  // namespace passid::control
