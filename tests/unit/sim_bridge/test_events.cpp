// Plant behaviour around the tests: falls and their event, reset, world edits, IMU, noise.
#include <gtest/gtest.h>

#include <cmath>

#include "passid/dynamics/kinematics.hpp"
#include "plant_test_support.hpp"

namespace passid::sim_bridge {
namespace {

TEST(SimPlantEvents, CollapseUnderZeroTorqueRaisesOneFallEventAndResetStandsAgain) {
  PlantConfig config = loadPlantConfig(test::defaultPlantConfig());
  config.fall.base_height_min = 0.0;  // only a link touching the ground can tell
  Plant plant(config);
  int calls = 0;
  FallEvent seen;
  plant.setFallCallback([&](const FallEvent& e) {
    ++calls;
    seen = e;
  });
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(plant.model().nj);
  while (!plant.fallen() && plant.time() < 3.0) plant.step(zero);
  ASSERT_TRUE(plant.fallen());
  for (int k = 0; k < 100; ++k) plant.step(zero);
  EXPECT_EQ(calls, 1);
  EXPECT_NE(seen.reason.find("touches the ground"), std::string::npos) << seen.reason;
  EXPECT_DOUBLE_EQ(seen.time, plant.fallEvent()->time);

  plant.reset();
  EXPECT_FALSE(plant.fallen());
  EXPECT_DOUBLE_EQ(plant.time(), 0.0);
  EXPECT_LT((plant.q() - plant.halfSitting()).norm(), 1e-9);
  EXPECT_EQ(plant.v().norm(), 0.0);
  EXPECT_EQ(plant.forceTorqueTruth(plant.forceTorqueIndex("left_ankle")).norm(), 0.0);
  // Standing again under PD + gravity compensation: no new fall, the feet carry the weight.
  test::PdGravityController control(plant.model(), plant.q(), plant.config().sole_frames,
                                    plant.timeStep());
  for (int k = 0; k < 300; ++k) plant.step(control(plant.q(), plant.v()));
  EXPECT_FALSE(plant.fallen());
  EXPECT_EQ(calls, 1);
  EXPECT_NEAR(plant.totalContactWrench()[2], plant.model().total_mass * 9.81,
              0.01 * plant.model().total_mass * 9.81);
}

TEST(SimPlantEvents, BaseBelowTheHeightThresholdIsAFall) {
  Plant plant(loadPlantConfig(test::defaultPlantConfig()));
  Eigen::VectorXd q = plant.q();
  q[2] = 0.5;  // below 0.55 m, in the air above the ground (feet 0.52 m lower)
  plant.setState(q, Eigen::VectorXd::Zero(plant.model().nv));
  plant.step(Eigen::VectorXd::Zero(plant.model().nj));
  ASSERT_TRUE(plant.fallen());
  EXPECT_NE(plant.fallEvent()->reason.find("base height"), std::string::npos)
      << plant.fallEvent()->reason;
}

TEST(SimPlantEvents, BodiesEnterAndLeaveAtTheirTimesOrOnDemand) {
  PlantConfig config = loadPlantConfig(test::defaultPlantConfig());
  BoxConfig platform;
  platform.name = "platform";
  platform.size << 0.4, 0.4, 0.1;
  platform.position << 1.5, 0.0, 0.05;
  platform.add_at = 0.01;
  platform.remove_at = 0.02;
  config.boxes.push_back(platform);
  Plant plant(config);
  test::PdGravityController control(plant.model(), plant.q(), plant.config().sole_frames,
                                    plant.timeStep());
  EXPECT_FALSE(plant.hasBody("platform"));
  while (plant.time() < 0.0105) plant.step(control(plant.q(), plant.v()));
  EXPECT_TRUE(plant.hasBody("platform"));
  while (plant.time() < 0.0205) plant.step(control(plant.q(), plant.v()));
  EXPECT_FALSE(plant.hasBody("platform"));

  BoxConfig crate;
  crate.name = "crate";
  crate.size << 0.2, 0.2, 0.2;
  crate.position << 1.0, 0.5, 0.1005;
  crate.mass = 2.0;
  plant.addBody(crate);  // add_at 0 <= now: enters at once, rests on the ground
  EXPECT_TRUE(plant.hasBody("crate"));
  EXPECT_THROW(plant.addBody(crate), ConfigError);
  for (int k = 0; k < 200; ++k) plant.step(control(plant.q(), plant.v()));
  EXPECT_NEAR(plant.bodyState("crate").position.z(), 0.1, 2e-3);
  plant.removeBody("crate");
  EXPECT_FALSE(plant.hasBody("crate"));
  EXPECT_THROW(plant.removeBody("crate"), ConfigError);
  plant.reset();  // the world as configured: the platform is scheduled again
  EXPECT_FALSE(plant.hasBody("platform"));
  EXPECT_THROW(plant.bodyState("crate"), ConfigError);
}

TEST(SimPlantEvents, ImuReadsGravityAtRestAndNoiseFollowsItsBiasAndSpread) {
  PlantConfig config = loadPlantConfig(test::defaultPlantConfig());
  Plant exact(config);
  test::PdGravityController control(exact.model(), exact.q(), exact.config().sole_frames,
                                    exact.timeStep());
  for (int k = 0; k < 200; ++k) exact.step(control(exact.q(), exact.v()));
  dynamics::Data data(exact.model());
  dynamics::forwardKinematics(exact.model(), data, exact.q());
  const dynamics::SE3 imu =
      dynamics::framePlacement(exact.model(), data, exact.model().requireFrame("imu_link"));
  const SensorReadings& s = exact.sensors();
  EXPECT_LT((s.imu_linear_acceleration - imu.R.transpose() * Eigen::Vector3d(0, 0, 9.81)).norm(),
            0.05);
  EXPECT_LT(s.imu_angular_velocity.norm(), 1e-2);
  EXPECT_LT(s.imu_orientation.angularDistance(Eigen::Quaterniond(imu.R)), 1e-12);
  EXPECT_EQ((s.joint_position - exact.q().tail(exact.model().nj)).norm(), 0.0);

  config.noise.joint_position = {0.01, 0.002};
  config.noise.ft_force = {1.0, 0.0};
  Plant noisy(config);
  double mean = 0.0, square = 0.0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    noisy.step(control(noisy.q(), noisy.v()));
    for (int j = 0; j < noisy.model().nj; ++j) {
      const double e = noisy.sensors().joint_position[j] - noisy.q()[7 + j];
      mean += e;
      square += e * e;
      ++n;
    }
  }
  mean /= n;
  const double spread = std::sqrt(square / n - mean * mean);
  EXPECT_NEAR(mean, 0.002, 0.001);
  EXPECT_NEAR(spread, 0.01, 0.001);
  const int left = noisy.forceTorqueIndex("left_ankle");
  EXPECT_GT((noisy.sensors().force_torque[left] - noisy.forceTorqueTruth(left)).head<3>().norm(),
            0.0);
}

}  // namespace
}  // namespace passid::sim_bridge
