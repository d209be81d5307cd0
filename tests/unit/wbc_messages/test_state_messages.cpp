// RobotState -> q, v: sizes and finiteness checked; without the ground-truth base (a controller
// that estimates it) the base fields are not read, so a NaN there does not matter; the IMU.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "passid/wbc_messages/state_messages.hpp"

namespace passid::wbc_messages {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

msg::RobotState stateWithNaNBase(int nj) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7 + nj), v = Eigen::VectorXd::Zero(6 + nj);
  q[6] = 1.0;
  for (int i = 0; i < nj; ++i) q[7 + i] = 0.1 * i, v[6 + i] = -0.2 * i;
  msg::RobotState s;
  vectorsToState(q, v, s);
  s.base_position().z(kNaN);
  s.base_linear_velocity().x(kNaN);
  s.imu_orientation().w(0.5), s.imu_orientation().x(0.5), s.imu_orientation().y(0.5);
  s.imu_orientation().z(0.5);
  s.imu_angular_velocity().y(0.25);
  s.imu_linear_acceleration().z(9.81);
  return s;
}

TEST(StateMessages, WithoutTheGroundTruthBaseANaNBaseIsNotRead) {
  const int nj = 4;
  const msg::RobotState s = stateWithNaNBase(nj);
  Eigen::VectorXd q(7 + nj), v(6 + nj);
  EXPECT_EQ(stateToVectors(s, nj, q, v), "robot_state: non-finite value");  // it reads the base
  EXPECT_EQ(stateToVectors(s, nj, q, v, false), "");
  EXPECT_TRUE(q.head<7>().array().isNaN().all());  // not the state's: never usable by mistake
  EXPECT_TRUE(v.head<6>().array().isNaN().all());
  EXPECT_DOUBLE_EQ(q[7 + 3], 0.3);
  EXPECT_DOUBLE_EQ(v[6 + 2], -0.4);
  msg::RobotState bad = s;
  bad.q()[1] = kNaN;  // a joint: unusable either way
  EXPECT_EQ(stateToVectors(bad, nj, q, v, false), "robot_state: non-finite value");
}

TEST(StateMessages, TheImuFields) {
  const estimation::ImuReading r = imuReading(stateWithNaNBase(2));
  EXPECT_DOUBLE_EQ(r.orientation.w(), 0.5);
  EXPECT_DOUBLE_EQ(r.orientation.x(), 0.5);
  EXPECT_DOUBLE_EQ(r.angular_velocity.y(), 0.25);
  EXPECT_DOUBLE_EQ(r.linear_acceleration.z(), 9.81);
}

}  // namespace
}  // namespace passid::wbc_messages
