// Closed loop of the controller on the rigid-contact plant: balance, CoM tracking, passivity.
#include <gtest/gtest.h>

#include <cmath>

#include "passid/dynamics/centroidal.hpp"
#include "rigid_contact_plant.hpp"
#include "test_support.hpp"

namespace passid::wbc {
namespace {

using testing::halfSitting;
using testing::talos;

TEST(ClosedLoop, BalancesInHalfSittingForTenSeconds) {
  const dynamics::Model& m = talos();
  const Eigen::VectorXd q0 = halfSitting();
  auto controller = buildControllerFromYaml(m, testing::controllerConfig(), q0);
  testing::RigidContactPlant plant(m, q0, {"left_sole_link", "right_sole_link"});
  dynamics::Data d(m);
  dynamics::forwardKinematics(m, d, q0);
  const dynamics::Vector3 com0 = dynamics::centerOfMass(m, d);
  double worst_com = 0.0, worst_passivity = -1e9;
  int fallbacks = 0;
  for (int k = 0; k < 10000; ++k) {
    const ControllerOutput& out = controller->step(k * 1e-3, plant.q(), plant.v());
    if (out.status != StepStatus::Ok) ++fallbacks;
    worst_passivity = std::max(worst_passivity, out.tank.h_dot - out.tank.port_power);
    plant.step(out.tau, 1e-3);
    dynamics::forwardKinematics(m, d, plant.q());
    worst_com = std::max(worst_com, (dynamics::centerOfMass(m, d) - com0).norm());
    if (k % 1000 == 0)
      printf("t=%.1f com err %.2e E=%.3f a=%.2f b=%.2f g=%.2f Bs=%.3f Bp=%.3f it=%d %.1fus\n",
             k * 1e-3, worst_com, out.tank.energy, out.tank.alpha, out.tank.beta, out.tank.gamma,
             out.tank.b_sigma, out.tank.b_phi, out.qp_iterations, out.timings.total_us);
  }
  EXPECT_EQ(fallbacks, 0);
  EXPECT_LT(worst_com, 5e-3);
  EXPECT_LT(worst_passivity, 1e-6);
}

}  // namespace
}  // namespace passid::wbc
