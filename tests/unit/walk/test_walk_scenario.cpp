// The 20 cm step walk (config/scenarios/walk_20cm.yaml) in one process on the Bullet plant.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/inprocess/run_inprocess.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"

namespace passid::inprocess {
namespace {

const std::string kWalk = std::string(PASSID_CONFIG_DIR) + "/scenarios/walk_20cm.yaml";

void maybeCsv(const run_analysis::RunResult& r, const std::string& name) {
  if (const char* prefix = std::getenv("PASSID_SCENARIO_CSV"))
    run_analysis::writeCsv(std::string(prefix) + name + ".csv", r.samples);
}

/// Extra overrides from PASSID_SCENARIO_SET ("a=1;b=2"), for experiments.
std::vector<std::string> extraOverrides() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("PASSID_SCENARIO_SET")) {
    std::string all = env;
    for (std::size_t a = 0; a < all.size();) {
      const std::size_t b = std::min(all.find(';', a), all.size());
      if (b > a) out.push_back(all.substr(a, b - a));
      a = b + 1;
    }
  }
  return out;
}

/// Runs config/scenarios/<file> in process (with the experiments' overrides), prints its summary,
/// writes its CSV when asked, and checks the walk's acceptance: no fall, >= 0.95 m, CoM RMS
/// <= 3 cm, not one independent violation.
run_analysis::RunResult walkAccepted(const std::string& file, const std::string& tag) {
  const scenario::Scenario s = scenario::loadScenario(
      std::string(PASSID_CONFIG_DIR) + "/scenarios/" + file, extraOverrides());
  run_analysis::RunResult r = runInProcess(s);
  std::cout << run_analysis::describe(r.summary);
  maybeCsv(r, tag);
  EXPECT_FALSE(r.summary.fell) << r.summary.fall_reason;
  EXPECT_GE(r.summary.distance_x, 0.95);
  EXPECT_LE(r.summary.com_rms, 0.03);
  EXPECT_EQ(r.summary.independent_violations, 0);
  return r;
}

TEST(WalkScenario, PassiveWalksOneMetreWithoutFalling) {
  const run_analysis::RunResult r = walkAccepted("walk_20cm.yaml", "walk_passive");
  EXPECT_EQ(r.summary.consistency_violations, 0);
  EXPECT_EQ(r.summary.fallbacks, 0);
}

TEST(WalkScenario, StepsUpTheFiveCentimetrePlatformWithHeightsFromTheOctoMap) {
  const run_analysis::RunResult r = walkAccepted("walk_platform.yaml", "walk_platform");
  EXPECT_EQ(r.summary.consistency_violations, 0);
  // both soles end on the platform (5 cm up), where the octree says its top is: the robot (its
  // ground-truth base) is 5 cm higher, and the soles are there as the controller sees them
  // (its estimated base loses about a millimetre of height per step, and the controller holds
  // the true robot that much higher: components/estimation/README.md)
  ASSERT_FALSE(r.samples.left_foot.empty());
  EXPECT_NEAR(r.samples.base_position.back().z() - r.samples.base_position.front().z(), 0.05, 0.01);
  EXPECT_NEAR(r.samples.left_foot.back().z(), 0.05, 0.012);
  EXPECT_NEAR(r.samples.right_foot.back().z(), 0.05, 0.012);
  EXPECT_NEAR(r.samples.left_foot_ref.back().z(), 0.05, 1e-9);
  EXPECT_LT(r.summary.base_position_error_rms, 0.01);
}

TEST(WalkScenario, WalksOnTheHardwareProfileOnItsEstimatedBase) {
  // walk_20cm_hw.yaml: delay, torque lag, joint friction, encoders, noise; the base estimated
  const run_analysis::RunResult r = walkAccepted("walk_20cm_hw.yaml", "walk_hw");
  EXPECT_GE(r.summary.base_position_error_rms, 0.0);  // estimated, and measured against the truth
  EXPECT_LE(r.summary.base_position_error_rms, 0.01);
}

TEST(WalkScenario, ThePostureThatFollowsThePlanKeepsTheCoMAtItsHeight) {
  // The first step and a half. With the posture held at half-sitting (the paper's), the swing
  // leg's lift fights the posture task and the CoM rises ~8 mm above its reference; the
  // posture that follows the walk (planner.walk.posture: plan) keeps it within a few mm.
  double drop[2] = {0.0, 0.0}, rms[2] = {0.0, 0.0};
  int i = 0;
  for (const char* mode : {"plan", "initial"}) {
    auto over = extraOverrides();
    over.push_back(std::string("planner.walk.posture=") + mode);
    over.push_back("duration=4.6");
    const run_analysis::RunResult r = runInProcess(scenario::loadScenario(kWalk, over));
    std::cout << mode << ": " << run_analysis::describe(r.summary);
    EXPECT_FALSE(r.summary.fell) << mode;
    EXPECT_EQ(r.summary.independent_violations, 0) << mode;
    drop[i] = r.summary.com_drop_max;
    rms[i++] = r.summary.com_rms;
  }
  EXPECT_LT(drop[0], 0.005);
  EXPECT_GT(drop[1], 0.007);
  EXPECT_LT(rms[0], 0.6 * rms[1]);
}

TEST(WalkScenario, ThePapersTankEmptiesAtTheFirstLiftOff) {
  // Sec. VI-B: "during the quasi-static swing the energy tank is emptied and beta decreases to
  // 0". With E_max 5 J and P_low -1 W and the paper's posture (half-sitting held) the tank
  // cannot pay the first swing.
  auto over = extraOverrides();
  over.push_back("planner.walk.tank_design.enabled=false");
  over.push_back("planner.walk.posture=initial");
  over.push_back("duration=6.0");
  const scenario::Scenario s = scenario::loadScenario(kWalk, over);
  const run_analysis::RunResult r = runInProcess(s);
  std::cout << run_analysis::describe(r.summary);
  maybeCsv(r, "walk_paper_tank");
  EXPECT_LT(r.summary.beta_min, 1e-3);  // beta reached 0
  EXPECT_GT(r.summary.beta_zero_time, 0.0);
  EXPECT_LT(r.summary.distance_x, 0.5);  // it does not get far
}

TEST(WalkScenario, DesignedTankCoversTheReferences) {
  const scenario::Scenario s = scenario::loadScenario(kWalk);
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  // the planner designs the tank with the plan; the controller is built with the plan's budget
  const Prepared built = prepare(s, plant);
  ASSERT_TRUE(built.tank_design.has_value());
  ASSERT_TRUE(built.cycle->tankBudget().has_value());
  const planning::TankDesign& d = *built.tank_design;
  const wbc::TankParameters& c = built.cycle->controller().settings().tank;
  std::cout << "leg " << d.leg_mass << " kg, swing " << d.swing_energy << " J, CoM " << d.com_energy
            << " J, peak " << d.peak_power << " W -> E_max " << d.e_max << " J, P_low " << d.p_low
            << " W\n";
  EXPECT_GT(d.leg_mass, 5.0);
  EXPECT_LT(d.leg_mass, 30.0);
  // TALOS leg lifted 5 cm: a few joules; the margins multiply
  EXPECT_GT(d.swing_energy, 2.0);
  EXPECT_NEAR(c.e_max, 3.0 * (d.swing_energy + d.com_energy), 1e-9);
  EXPECT_DOUBLE_EQ(c.p_low, -2.0 * d.peak_power);
  EXPECT_DOUBLE_EQ(c.e_min, 0.1);
  EXPECT_EQ(d.friction_energy, 0.0);  // no joint friction given: none budgeted
}

TEST(WalkScenario, TheDesignedTankBudgetsTheJointFrictionAlongThePlannedPosture) {
  const std::string file = std::string(PASSID_CONFIG_DIR) + "/scenarios/walk_20cm_hw.yaml";
  const auto design = [&](const std::vector<std::string>& over) {
    const scenario::Scenario s = scenario::loadScenario(file, over);
    sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
    return *prepare(s, plant).tank_design;
  };
  const planning::TankDesign d = design({});
  std::cout << "friction " << d.friction_energy << " J, peak " << d.friction_power << " W -> E_max "
            << d.e_max << " J, P_low " << d.p_low << " W\n";
  EXPECT_NEAR(d.e_max, 3.0 * (d.swing_energy + d.com_energy + d.friction_energy), 1e-9);
  EXPECT_NEAR(d.p_low, -2.0 * (d.peak_power + d.friction_power), 1e-9);
  // 12 leg joints swinging tenths of a radian per step, 11 steps, 1 N.m: tens of joules
  EXPECT_GT(d.friction_energy, 5.0);
  EXPECT_LT(d.friction_energy, 100.0);
  // Coulomb alone: linear in the coefficient
  const planning::TankDesign c1 = design({"planner.walk.tank_design.joint_friction.viscous=0"});
  const planning::TankDesign c2 = design({"planner.walk.tank_design.joint_friction.viscous=0",
                                          "planner.walk.tank_design.joint_friction.coulomb=2.0"});
  EXPECT_NEAR(c2.friction_energy, 2.0 * c1.friction_energy, 1e-9);
  EXPECT_LT(c1.friction_energy, d.friction_energy);
  // the posture held (the paper's): no planned joint path, nothing budgeted
  EXPECT_EQ(design({"planner.walk.posture=initial"}).friction_energy, 0.0);
  EXPECT_THROW(design({"planner.walk.tank_design.joint_friction.coulomb=-1"}),
               scenario::ScenarioError);
}

}  // namespace
}  // namespace passid::inprocess
