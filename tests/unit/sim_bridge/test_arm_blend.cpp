// ArmBlend and PostureHold: the ramp's ends and its reversal, the hold's saturation.
#include <gtest/gtest.h>

#include "passid/sim_bridge/arm_blend.hpp"

using passid::sim_bridge::ArmBlend;
using passid::sim_bridge::PostureHold;

TEST(ArmBlend, RampsLinearlyAndReversesFromWhereItIs) {
  ArmBlend a(false, 0.5);
  EXPECT_EQ(a.advance(0.001), 0.0);  // disarmed stays at the hold
  a.request(true);
  for (int k = 1; k <= 200; ++k) EXPECT_NEAR(a.advance(0.001), 0.002 * k, 1e-12);
  EXPECT_TRUE(a.ramping());
  a.request(false);  // reversed at 0.4: back to 0 in 0.2 s, not 0.5
  for (int k = 0; k < 199; ++k) a.advance(0.001);
  EXPECT_NEAR(a.weight(), 0.002, 1e-12);
  EXPECT_EQ(a.advance(0.001), 0.0);
  EXPECT_EQ(a.advance(0.001), 0.0);
  EXPECT_FALSE(a.ramping());
  a.setRamp(0.0);  // no ramp: at once
  a.request(true);
  EXPECT_EQ(a.advance(0.001), 1.0);
}

TEST(ArmBlend, TheEndsAreExactlyOneTorqueOrTheOther) {
  Eigen::VectorXd ctrl(3), hold(3), out(3);
  ctrl << 1e300, -3.0, 0.1;
  hold << 2.0, 5.0, -7.0;
  ArmBlend::blend(0.0, ctrl, hold, out);
  EXPECT_EQ(out, hold);  // nothing of a command, however large
  ArmBlend::blend(1.0, ctrl, hold, out);
  EXPECT_EQ(out, ctrl);
  ctrl << 1.0, -3.0, 0.1;
  ArmBlend::blend(0.25, ctrl, hold, out);
  EXPECT_DOUBLE_EQ(out[1], 0.25 * -3.0 + 0.75 * 5.0);
}

TEST(PostureHold, SpringSaturatesAtTheEffortAndTheDamperOpposesMotion) {
  Eigen::VectorXd q_hold = Eigen::VectorXd::Zero(2), effort(2), tau(2), q(2), v(2);
  effort << 100.0, 10.0;
  q << -0.05, 1.0;  // half the saturation angle; far beyond it
  v << 0.0, 0.0;
  PostureHold::torque(q_hold, q, v, effort, tau);
  EXPECT_DOUBLE_EQ(tau[0], 50.0);
  EXPECT_DOUBLE_EQ(tau[1], -10.0);
  q.setZero();
  v << 2.0, -1.0;
  PostureHold::torque(q_hold, q, v, effort, tau);
  EXPECT_DOUBLE_EQ(tau[0], -100.0 * 0.05 * 2.0);
  EXPECT_DOUBLE_EQ(tau[1], 10.0 * 0.05);
}
