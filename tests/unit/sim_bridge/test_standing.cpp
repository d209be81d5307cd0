// TALOS stands in half-sitting for 10 s under joint PD + gravity compensation (passid::dynamics).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "plant_test_support.hpp"

namespace passid::sim_bridge {
namespace {

TEST(SimPlantStanding, HalfSittingTenSecondsUnderPdAndGravityCompensation) {
  Plant plant(loadPlantConfig(test::defaultPlantConfig()));
  const dynamics::Model& model = plant.model();
  test::PdGravityController control(model, plant.q(), plant.config().sole_frames, plant.timeStep());
  const int left = plant.forceTorqueIndex("left_ankle");
  const int right = plant.forceTorqueIndex("right_ankle");
  const double weight = model.total_mass * 9.81;
  const Eigen::Vector3d p0 = plant.q().head<3>();
  double worst_drift = 0.0, worst_force = 0.0;
  const int steps = static_cast<int>(std::lround(10.0 / plant.timeStep()));
  for (int k = 0; k < steps; ++k) {
    plant.step(control(plant.q(), plant.v()));
    ASSERT_FALSE(plant.fallen()) << plant.fallEvent()->reason << " at t = " << plant.time();
    worst_drift = std::max(worst_drift, (plant.q().head<3>() - p0).norm());
    // Soles stay level: their z axes are the world's, so the sensors' z is vertical.
    const double fz = plant.forceTorqueTruth(left)[2] + plant.forceTorqueTruth(right)[2];
    if (k >= 100) worst_force = std::max(worst_force, std::abs(fz - weight) / weight);
  }
  std::cout << "[ standing ] worst base drift " << worst_drift * 1e3
            << " mm, worst |sum Fz - m g| / m g " << worst_force << " after 0.1 s, base at "
            << plant.q().head<3>().transpose() << "\n";
  EXPECT_LT(worst_drift, 1e-3);
  EXPECT_LT(worst_force, 0.01);
  // Only the feet carry the robot: the total contact force is the sum of the two sensors'.
  EXPECT_NEAR(plant.totalContactWrench()[2],
              plant.forceTorqueTruth(left)[2] + plant.forceTorqueTruth(right)[2], 1e-6);
  EXPECT_LT(plant.totalContactWrench().head<2>().norm(), 0.01 * weight);
}

}  // namespace
}  // namespace passid::sim_bridge
