// The plant's actuators and encoders on the real Bullet plant: a step command's delay and time
// constant measured from the applied torque, joint Coulomb friction (holds, yields, dissipates),
// quantised positions, differentiated velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "passid/scenario/scenario.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"
#include "plant_test_support.hpp"

namespace passid::sim_bridge {
namespace {

PlantConfig withActuators(int delay, double time_constant) {
  PlantConfig c = loadPlantConfig(test::defaultPlantConfig());
  c.actuators.delay_steps = delay;
  c.actuators.time_constant = time_constant;
  return c;
}

/// The applied torque of `joint` per step when every other command is 0 and that joint's is a
/// step of `size` from step 0 (the robot sags meanwhile: the actuators do not depend on it).
std::vector<double> stepResponse(Plant& plant, int joint, double size, int steps) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(plant.model().nj);
  tau[joint] = size;
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    plant.step(tau);
    out.push_back(plant.sensors().joint_torque[joint]);
  }
  return out;
}

TEST(Actuators, DelayAndTimeConstantAreThoseOfTheProfile) {
  for (const auto& [delay, tc] : {std::pair{0, 0.0}, std::pair{3, 0.005}, std::pair{1, 0.02}}) {
    SCOPED_TRACE("delay " + std::to_string(delay) + ", T " + std::to_string(tc));
    Plant plant(withActuators(delay, tc));
    const int j = *plant.model().jointId("arm_left_4_joint");
    const double step = 5.0;  // N.m, within the joint's limit beyond the hold
    const std::vector<double> r = stepResponse(plant, j, step, 200);
    // the applied torque first moves `delay` steps after the command
    int first = 0;
    while (first < 200 && std::abs(r[static_cast<std::size_t>(first)]) < 0.02 * step) ++first;
    EXPECT_EQ(first, delay);
    // 63.2 % of the step after the delay + T (to within a step)
    int rise = first;
    while (rise < 200 && r[static_cast<std::size_t>(rise)] < (1.0 - std::exp(-1.0)) * step) ++rise;
    const double measured_tc = (rise - delay + 1) * plant.config().time_step;
    EXPECT_NEAR(measured_tc, std::max(tc, plant.config().time_step), 1.5e-3);
    EXPECT_NEAR(r.back(), step, 0.05 * step);
  }
}

/// Half a second with every joint but `joint` held by a stiff PD at the reset configuration and a
/// constant torque on `joint`; returns its travel and the friction's work on it (J).
std::pair<double, double> pushAgainstFriction(Plant& plant, int joint, double torque) {
  const Eigen::VectorXd q0 = plant.q();
  const int nj = plant.model().nj;
  Eigen::VectorXd tau(nj);
  double work = 0.0;
  for (int k = 0; k < 500; ++k) {
    for (int j = 0; j < nj; ++j)
      tau[j] = 3000.0 * (q0[7 + j] - plant.q()[7 + j]) - 60.0 * plant.v()[6 + j];
    tau[joint] = torque;
    const double before = plant.q()[7 + joint];
    plant.step(tau);
    work += plant.jointFrictionTorque()[joint] * (plant.q()[7 + joint] - before);
  }
  return {std::abs(plant.q()[7 + joint] - q0[7 + joint]), work};
}

TEST(JointFriction, CoulombHoldsBelowItsLevelAndTakesItsLevelTimesTheTravelAbove) {
  // the torso's yaw (no gravity load about a vertical axis), 2 N.m of Coulomb friction, no
  // viscous damping
  PlantConfig c = loadPlantConfig(test::defaultPlantConfig());
  c.joint_default.friction = 2.0;
  c.joint_default.damping = 0.0;
  {
    Plant plant(c);
    const int j = *plant.model().jointId("torso_1_joint");
    const auto [travel, work] = pushAgainstFriction(plant, j, 1.0);  // half the friction: holds
    EXPECT_LT(travel, 1e-4);
    // stuck, the joint trembles by micro-radians and Bullet's constraint friction (a velocity
    // motor, solved with the warm-started impulses) trades about 2e-5 J over the 0.5 s: 40 uW,
    // against the tens of mW the controller's tasks lose to friction on the hardware profile
    EXPECT_LT(std::abs(work), 1e-4);
  }
  {
    Plant plant(c);
    const int j = *plant.model().jointId("torso_1_joint");
    const auto [travel, work] = pushAgainstFriction(plant, j, 6.0);  // three times: it turns
    EXPECT_GT(travel, 0.01);
    // the friction takes 2 N.m times the travel (it only dissipates)
    EXPECT_LT(work, 0.0);
    EXPECT_NEAR(-work, 2.0 * travel, 0.1 * 2.0 * travel);
  }
}

TEST(Encoders, PositionsAreQuantisedAndVelocityIsTheFilteredDifference) {
  // 4096 counts: every reading a multiple of the resolution, within half of it of the truth;
  // 2^19 counts (the hardware profile's) and a 100 Hz filter: the velocity follows a 2 Hz
  // elbow swing with a small lag
  for (const double counts : {4096.0, 524288.0}) {
    SCOPED_TRACE(counts);
    PlantConfig c = loadPlantConfig(test::defaultPlantConfig());
    c.encoders.counts_per_revolution = counts;
    c.encoders.differentiated_velocity = true;
    c.encoders.velocity_cutoff = 100.0;
    Plant plant(c);
    const double res = 2.0 * M_PI / counts;
    const int j = *plant.model().jointId("arm_left_4_joint");
    Eigen::VectorXd q_ref = plant.q();
    test::PdGravityController hold(plant.model(), q_ref, {"left_sole_link", "right_sole_link"},
                                   c.time_step);
    double err2 = 0.0, vel2 = 0.0;
    for (int k = 0; k < 1000; ++k) {
      const double t = k * c.time_step;
      Eigen::VectorXd tau = hold(plant.q(), plant.v());
      tau[j] += 15.0 * std::sin(2.0 * M_PI * 2.0 * t);  // a 2 Hz swing of the elbow
      plant.step(tau);
      const auto& s = plant.sensors();
      for (int i = 0; i < plant.model().nj; ++i) {
        const double n = s.joint_position[i] / res;
        ASSERT_NEAR(n, std::round(n), 1e-6 * std::max(1.0, std::abs(n)))
            << plant.model().joint_names[i];
        ASSERT_LE(std::abs(s.joint_position[i] - plant.q()[7 + i]), 0.5 * res * (1 + 1e-9));
      }
      if (k >= 200) {
        err2 += std::pow(s.joint_velocity[j] - plant.v()[6 + j], 2);
        vel2 += std::pow(plant.v()[6 + j], 2);
      }
    }
    ASSERT_GT(vel2, 0.0);
    if (counts > 1e5) {
      EXPECT_LT(std::sqrt(err2 / vel2), 0.2);
    }
  }
}

TEST(Encoders, ExactByDefault) {
  Plant plant(loadPlantConfig(test::defaultPlantConfig()));
  plant.step(Eigen::VectorXd::Zero(plant.model().nj));
  for (int i = 0; i < plant.model().nj; ++i) {
    EXPECT_EQ(plant.sensors().joint_position[i], plant.q()[7 + i]);
    EXPECT_EQ(plant.sensors().joint_velocity[i], plant.v()[6 + i]);
  }
}

TEST(ActuatorConfig, BadValuesAreNamed) {
  const std::string file = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  auto message = [&](const std::string& set) {
    try {
      scenarioPlantConfig(scenario::loadScenario(file, {set}));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // the hardware profile has every key; the ideal file has the sections too
  EXPECT_NE(message("sim.actuators.delay_steps=-1").find("actuators.delay_steps"),
            std::string::npos);
  EXPECT_NE(message("sim.actuators.time_constant=2").find("actuators.time_constant"),
            std::string::npos);
  EXPECT_NE(message("sim.encoders.velocity=estimated").find("'estimated' is not exact or"),
            std::string::npos);
  EXPECT_NE(message("sim.encoders.velocity_cutoff=600").find("encoders.velocity_cutoff"),
            std::string::npos);
}

TEST(HardwareProfile, LoadsWithItsActuatorsAndEncoders) {
  const PlantConfig c = loadPlantConfig(test::configPath("sim/talos_plant_hw.yaml"));
  EXPECT_GE(c.actuators.delay_steps, 1);
  EXPECT_GT(c.actuators.time_constant, 0.0);
  EXPECT_GT(c.encoders.counts_per_revolution, 0.0);
  EXPECT_TRUE(c.encoders.differentiated_velocity);
  Plant plant(c);  // builds and steps
  plant.step(Eigen::VectorXd::Zero(plant.model().nj));
}

}  // namespace
}  // namespace passid::sim_bridge
