// Wrist F/T under a known push of a block on the tool, and the reading after the block is removed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "plant_test_support.hpp"

namespace passid::sim_bridge {
namespace {

/// A free 10 cm cube of `mass` 1 mm beyond the tool tip at half-sitting, one face flush with the
/// tip's end face (the tool axis is -z of the tip frame), removed at `remove_at`.
BoxConfig blockOnTheTool(const PlantConfig& config, double mass, double remove_at) {
  Plant probe(config);
  dynamics::Data data(probe.model());
  dynamics::forwardKinematics(probe.model(), data, probe.q());
  const dynamics::SE3 tip = dynamics::framePlacement(
      probe.model(), data, probe.model().requireFrame("left_tool_tip_link"));
  BoxConfig block;
  block.name = "block";
  block.size = Eigen::Vector3d::Constant(0.1);
  block.mass = mass;
  block.friction = 0.5;
  block.position = tip.p - tip.R.col(2) * (0.001 + 0.05);
  const Eigen::Quaterniond r(tip.R);
  block.quaternion_xyzw << r.x(), r.y(), r.z(), r.w();
  block.remove_at = remove_at;
  return block;
}

// Gravity off, no ground, the robot floating at half-sitting with its joints held by a PD. A
// free 1 kg block sits 1 mm beyond the tool tip on the tool axis and is pushed with a constant
// 20 N towards the tool; the robot is pushed away and turns, the block hits, slides and rolls
// on the tool. At every step the contact force on the block is known exactly from its motion,
// m (v1 - v0) = F dt + contact impulse, and the robot's momentum change over the step (computed
// by passid::dynamics from the plant state) is the contact force on the robot: both must match
// the wrist reading (normal and friction impulses, their signs, the frames).
TEST(SimPlantForceTorque, FloatingRobotWristReadingIsTheBlockForceAndTheMomentumChange) {
  PlantConfig config = loadPlantConfig(test::defaultPlantConfig());
  config.ground.enabled = false;
  config.gravity.setZero();
  const double push = 20.0, block_mass = 1.0, remove_at = 1.5;
  config.boxes.push_back(blockOnTheTool(config, block_mass, remove_at));
  Plant plant(config);
  const dynamics::Model& model = plant.model();
  dynamics::Data data(model);
  test::PdGravityController hold(model, plant.q(), {}, plant.timeStep());
  const int wrist = plant.forceTorqueIndex("left_wrist");
  const int right_wrist = plant.forceTorqueIndex("right_wrist");
  const int wrist_frame = model.requireFrame("wrist_left_ft_link");
  const double dt = plant.timeStep();

  dynamics::forwardKinematics(model, data, plant.q());
  const Eigen::Vector3d direction =
      dynamics::framePlacement(model, data, model.requireFrame("left_tool_tip_link")).R.col(2);
  double worst_block = 0.0, worst_momentum = 0.0;
  int in_contact = 0;
  while (plant.time() < remove_at - 0.5 * dt) {
    const Eigen::Vector3d vb0 = plant.bodyState("block").linear_velocity;
    dynamics::computeCentroidal(model, data, plant.q(), plant.v());
    const Eigen::Vector3d p0 = data.hg.head<3>();
    plant.applyBodyForce("block", push * direction);
    plant.step(hold(plant.q(), plant.v()));
    dynamics::computeCentroidal(model, data, plant.q(), plant.v());
    const Eigen::Vector3d robot_force = (data.hg.head<3>() - p0) / dt;
    const Eigen::Vector3d on_block =
        block_mass * (plant.bodyState("block").linear_velocity - vb0) / dt - push * direction;
    dynamics::forwardKinematics(model, data, plant.q());
    const dynamics::SE3 oMs = dynamics::framePlacement(model, data, wrist_frame);
    const Vector6& w = plant.forceTorqueTruth(wrist);
    const Eigen::Vector3d reading = oMs.R * w.head<3>();  // world axes
    if (on_block.norm() > 1.0) ++in_contact;
    // The sensor reports the environment's wrench on the tool: minus the tool's force on the block.
    worst_block = std::max(worst_block, (reading + on_block).norm());
    worst_momentum =
        std::max(worst_momentum, (reading - robot_force).norm() - 1e-2 * reading.norm());
    EXPECT_NEAR(plant.forceTorqueTruth(right_wrist).norm(), 0.0, 1e-12);
  }
  std::cout << "[ floating wrist F/T ] steps in contact " << in_contact
            << "; worst |reading + force on block| " << worst_block
            << " N; worst |reading - robot momentum rate| - 1% " << worst_momentum << " N\n";
  EXPECT_GT(in_contact, 500);
  EXPECT_LT(worst_block, 1e-6);
  EXPECT_LT(worst_momentum, 0.05);
}

// Gravity on, TALOS standing in half-sitting under joint PD + gravity compensation. A free 1 kg
// block, its weight cancelled by an applied force, sits 1 mm beyond the tool tip with a face
// flush to the tip's end face and is pushed with 20 N along the tool axis. Once it rests on the
// tool, the tool's force on the block is exactly minus the push; the wrist sensor (the
// environment's wrench on the tool side) must read +push along the tip's z. The block is then
// removed while pressed on the tool, by its configured remove_at: the reading drops to zero.
TEST(SimPlantForceTorque, WristReadsTheToolForceOnAPushedBlockAndZeroOnceItIsRemoved) {
  PlantConfig config = loadPlantConfig(test::defaultPlantConfig());
  const double push = 20.0, block_mass = 1.0, remove_at = 1.5;
  config.boxes.push_back(blockOnTheTool(config, block_mass, remove_at));
  Plant plant(config);
  const dynamics::Model& model = plant.model();
  dynamics::Data data(model);
  test::PdGravityController control(model, plant.q(), plant.config().sole_frames, plant.timeStep());
  const int wrist = plant.forceTorqueIndex("left_wrist");
  const int left = plant.forceTorqueIndex("left_ankle"),
            right = plant.forceTorqueIndex("right_ankle");
  const double dt = plant.timeStep();
  dynamics::forwardKinematics(model, data, plant.q());
  const int tip_frame = model.requireFrame("left_tool_tip_link");
  const Eigen::Vector3d direction = dynamics::framePlacement(model, data, tip_frame).R.col(2);
  const Eigen::Vector3d block_force = push * direction - block_mass * plant.config().gravity;

  Vector6 mean = Vector6::Zero();
  double worst_block = 0.0, worst_sum = 0.0;
  int averaged = 0;
  while (plant.time() < remove_at - 0.5 * dt) {
    const Eigen::Vector3d vb0 = plant.bodyState("block").linear_velocity;
    plant.applyBodyForce("block", block_force);
    plant.step(control(plant.q(), plant.v()));
    ASSERT_FALSE(plant.fallen()) << plant.fallEvent()->reason;
    const Eigen::Vector3d on_block =
        block_mass * (plant.bodyState("block").linear_velocity - vb0) / dt - block_force -
        block_mass * plant.config().gravity;
    dynamics::forwardKinematics(model, data, plant.q());
    const dynamics::SE3 oMs =
        dynamics::framePlacement(model, data, model.requireFrame("wrist_left_ft_link"));
    const Vector6& w = plant.forceTorqueTruth(wrist);
    worst_block = std::max(worst_block, (oMs.R * w.head<3>() + on_block).norm());
    // Every contact is on a foot or on the tool: the sensors add up to the total contact force.
    Eigen::Vector3d sum = oMs.R * w.head<3>();
    for (int s : {left, right}) {
      const dynamics::SE3 oMf = dynamics::framePlacement(
          model, data, model.requireFrame(plant.config().force_torque[s].frame));
      sum += oMf.R * plant.forceTorqueTruth(s).head<3>();
    }
    worst_sum = std::max(worst_sum, (sum - plant.totalContactWrench().head<3>()).norm());
    if (plant.time() > remove_at - 0.5) {
      // In the tip frame (same axes as the sensor's, see talos.yaml: a pure translation along z).
      const dynamics::SE3 oMt = dynamics::framePlacement(model, data, tip_frame);
      Vector6 in_tip;
      in_tip << oMt.R.transpose() * oMs.R * w.head<3>(), oMt.R.transpose() * oMs.R * w.tail<3>();
      mean += in_tip;
      ++averaged;
    }
  }
  mean /= averaged;
  std::cout << "[ wrist F/T ] mean reading over the last 0.5 s (tip axes) " << mean.transpose()
            << "; push " << push << " N; worst |reading + force on block| " << worst_block
            << " N\n";
  EXPECT_LT(worst_block, 1e-6);
  EXPECT_LT(worst_sum, 1e-6);
  EXPECT_NEAR(mean[2], push, 0.01 * push);
  EXPECT_LT(mean.head<2>().norm(), 0.01 * push);
  // The push acts on the tool axis, which passes through the sensor origin: almost no torque.
  EXPECT_LT(mean.tail<3>().norm(), 0.02 * push * 0.3);
  ASSERT_TRUE(plant.hasBody("block"));
  EXPECT_GT(plant.forceTorqueTruth(wrist).head<3>().norm(), 0.9 * push);

  // remove_at: the block leaves the world while pressed on the tool; the reading drops to 0.
  plant.step(control(plant.q(), plant.v()));
  EXPECT_FALSE(plant.hasBody("block"));
  EXPECT_LT(plant.forceTorqueTruth(wrist).norm(), 1e-9);
  for (int k = 0; k < 200; ++k) plant.step(control(plant.q(), plant.v()));
  EXPECT_LT(plant.forceTorqueTruth(wrist).norm(), 1e-9);
  EXPECT_FALSE(plant.fallen());
}

}  // namespace
}  // namespace passid::sim_bridge
