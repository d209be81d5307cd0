// Contact-free plant: momentum conservation of a thrown robot, and one step against
// forwardDynamics.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/forward_dynamics.hpp"
#include "plant_test_support.hpp"

namespace passid::sim_bridge {
namespace {

PlantConfig contactFree() {
  PlantConfig c = loadPlantConfig(test::defaultPlantConfig());
  c.ground.enabled = false;
  return c;
}

/// Half-sitting lifted 1 m, with a throw: base twist and joint rates.
void throwState(const Plant& plant, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& v,
                double joint_rate) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q = plant.halfSitting();
  q[2] += 1.0;
  v.setZero(plant.model().nv);
  v.head<3>() << 0.4, -0.3, 1.5;
  v.segment<3>(3) << 0.8, -0.5, 1.2;
  for (int j = 0; j < plant.model().nj; ++j) v[6 + j] = joint_rate * u(rng);
  // The grippers rest on their stops at half-sitting: open them so that no stop acts.
  for (const char* name : {"gripper_left_joint", "gripper_right_joint"})
    q[7 + *plant.model().jointId(name)] = -0.5;
}

struct MomentumDrift {
  double linear = 0.0, angular = 0.0;  // worst |h(t) - h(0)| over the run
  double h0_linear = 0.0, h0_angular = 0.0;
  double joint_travel = 0.0;
};

/// Throws the robot with gravity off and zero torque for `duration` at step `dt` and tracks the
/// centroidal momentum computed by passid::dynamics from the plant's state.
MomentumDrift throwAndTrack(double dt, double duration) {
  PlantConfig config = contactFree();
  config.gravity.setZero();
  config.time_step = dt;
  Plant plant(config);
  const dynamics::Model& model = plant.model();
  dynamics::Data data(model);
  std::mt19937 rng(7);
  Eigen::VectorXd q, v;
  throwState(plant, rng, q, v, 1.0);
  plant.setState(q, v);
  dynamics::computeCentroidal(model, data, plant.q(), plant.v());
  const dynamics::Vector6 h0 = data.hg;
  MomentumDrift d;
  d.h0_linear = h0.head<3>().norm();
  d.h0_angular = h0.tail<3>().norm();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nj);
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    plant.step(zero);
    dynamics::computeCentroidal(model, data, plant.q(), plant.v());
    d.linear = std::max(d.linear, (data.hg.head<3>() - h0.head<3>()).norm());
    d.angular = std::max(d.angular, (data.hg.tail<3>() - h0.tail<3>()).norm());
  }
  d.joint_travel = (plant.q().tail(model.nj) - q.tail(model.nj)).norm();
  return d;
}

TEST(SimPlantFreeFloating, ThrownRobotConservesLinearAndAngularMomentum) {
  // Joint damping, friction and stops are internal torques: they leave the momentum alone.
  // Bullet's semi-implicit Euler conserves it to first order in dt, so the drift must be small
  // and halve with the step.
  const MomentumDrift d1 = throwAndTrack(1e-3, 2.0);
  const MomentumDrift d2 = throwAndTrack(5e-4, 2.0);
  std::cout << "[ momentum ] |h0| linear " << d1.h0_linear << " kg.m/s, angular " << d1.h0_angular
            << " kg.m^2/s; worst change over 2 s at dt = 1 ms: linear " << d1.linear << ", angular "
            << d1.angular << "; at dt = 0.5 ms: " << d2.linear << ", " << d2.angular << "\n";
  EXPECT_GT(d1.joint_travel, 0.3);  // the limbs moved: a real throw, not a rigid drift
  EXPECT_LT(d1.linear, 1e-3 * d1.h0_linear);
  EXPECT_LT(d1.angular, 5e-3 * d1.h0_angular);
  EXPECT_LT(d2.linear, 0.6 * d1.linear);
  EXPECT_LT(d2.angular, 0.6 * d1.angular);
}

TEST(SimPlantFreeFloating, OneStepMatchesOurForwardDynamics) {
  Plant plant(contactFree());
  const dynamics::Model& model = plant.model();
  dynamics::Data data(model);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = plant.timeStep();
  const double damping = plant.config().joint_default.damping;
  Eigen::VectorXd q, v, tau(model.nj), tau_full = Eigen::VectorXd::Zero(model.nv), dq(model.nv),
                                       q_pred(model.nq);
  for (int trial = 0; trial < 20; ++trial) {
    throwState(plant, rng, q, v, 2.0);
    for (int j = 0; j < model.nj; ++j) tau[j] = 0.8 * model.effort_limit[j] * u(rng);
    tau[3] = 2.0 * model.effort_limit[3];  // a knee command beyond its limit is saturated
    plant.setState(q, v);
    const Eigen::VectorXd q0 = plant.q(), v0 = plant.v();
    tau_full.tail(model.nj) = tau;
    tau_full[6 + 3] = model.effort_limit[3];
    tau_full.tail(model.nj) -= damping * v0.tail(model.nj);  // the plant's viscous damping
    const Eigen::VectorXd a = dynamics::forwardDynamics(model, data, q0, v0, tau_full);
    plant.step(tau);
    const Eigen::VectorXd a_plant = (plant.v() - v0) / dt;
    EXPECT_DOUBLE_EQ(plant.sensors().joint_torque[3], model.effort_limit[3]);
    // Joints: Bullet's semi-implicit Euler adds dt * qdd, so only round-off separates them.
    const double joint_err =
        (a_plant.tail(model.nj) - a.tail(model.nj)).norm() / std::max(1.0, a.norm());
    // Base: Bullet integrates world-frame velocities and we read them in the moved base frame,
    // an O(dt |w| |v, a|) difference.
    const double bound =
        2.0 * dt * (v0.segment<3>(3).norm() + 1.0) * (a.head<6>().norm() + v0.head<6>().norm());
    const double base_err = (a_plant.head<6>() - a.head<6>()).norm();
    EXPECT_LT(joint_err, 1e-8) << "trial " << trial;
    EXPECT_LT(base_err, bound) << "trial " << trial << " |a_base| " << a.head<6>().norm();
    EXPECT_LT(base_err, 1e-2 * a.head<6>().norm() + 1e-3) << "trial " << trial;
    // Positions: q1 = q0 (+) v1 dt to second order.
    dynamics::integrate(model, q0, plant.v(), dt, q_pred);
    dynamics::difference(model, q_pred, plant.q(), dq);
    EXPECT_LT(dq.norm(), 10.0 * dt * dt * (1.0 + v0.norm() * v0.norm())) << "trial " << trial;
    if (trial == 0)
      std::cout << "[ one step ] joint rel. error " << joint_err << ", base error " << base_err
                << " (|a_base| " << a.head<6>().norm() << ", bound " << bound
                << "), position error " << dq.norm() << "\n";
  }
}

}  // namespace
}  // namespace passid::sim_bridge
