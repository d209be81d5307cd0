// State conversions: copies between fixed arrays and Eigen vectors.
#include "passid/wbc_messages/state_messages.hpp"

#include <cmath>
#include <limits>

namespace passid::wbc_messages {

std::string stateToVectors(const msg::RobotState& s, int nj, Eigen::Ref<Eigen::VectorXd> q,
                           Eigen::Ref<Eigen::VectorXd> v, bool ground_truth_base) {
  if (s.nj() != nj || nj > static_cast<int>(s.q().size())) return "robot_state: wrong joint count";
  if (q.size() != 7 + nj || v.size() != 6 + nj) return "robot_state: wrong vector sizes";
  if (ground_truth_base) {
    const auto& p = s.base_position();
    const auto& o = s.base_orientation();
    const auto& lv = s.base_linear_velocity();
    const auto& av = s.base_angular_velocity();
    q[0] = p.x(), q[1] = p.y(), q[2] = p.z();
    q[3] = o.x(), q[4] = o.y(), q[5] = o.z(), q[6] = o.w();
    v[0] = lv.x(), v[1] = lv.y(), v[2] = lv.z();
    v[3] = av.x(), v[4] = av.y(), v[5] = av.z();
  } else {
    q.head<7>().setConstant(std::numeric_limits<double>::quiet_NaN());
    v.head<6>().setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  for (int i = 0; i < nj; ++i) {
    q[7 + i] = s.q()[i];
    v[6 + i] = s.v()[i];
  }
  const int base_q = ground_truth_base ? 0 : 7, base_v = ground_truth_base ? 0 : 6;
  if (!q.tail(q.size() - base_q).allFinite() || !v.tail(v.size() - base_v).allFinite() ||
      !std::isfinite(s.t()))
    return "robot_state: non-finite value";
  return {};
}

void vectorsToState(const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, msg::RobotState& s) {
  const int nj = static_cast<int>(q.size()) - 7;
  s.nj(static_cast<uint16_t>(nj));
  s.base_position().x(q[0]), s.base_position().y(q[1]), s.base_position().z(q[2]);
  s.base_orientation().x(q[3]), s.base_orientation().y(q[4]);
  s.base_orientation().z(q[5]), s.base_orientation().w(q[6]);
  s.base_linear_velocity().x(v[0]), s.base_linear_velocity().y(v[1]);
  s.base_linear_velocity().z(v[2]);
  s.base_angular_velocity().x(v[3]), s.base_angular_velocity().y(v[4]);
  s.base_angular_velocity().z(v[5]);
  for (int i = 0; i < nj; ++i) {
    s.q()[i] = q[7 + i];
    s.v()[i] = v[6 + i];
  }
}

dynamics::Vector6 wrench(const msg::RobotState& s, int i) {
  const auto& w = s.wrench()[static_cast<size_t>(i)];
  dynamics::Vector6 out;
  out << w.force().x(), w.force().y(), w.force().z(), w.torque().x(), w.torque().y(),
      w.torque().z();
  return out;
}

void setWrench(msg::Wrench& out, const dynamics::Vector6& w) {
  out.force().x(w[0]), out.force().y(w[1]), out.force().z(w[2]);
  out.torque().x(w[3]), out.torque().y(w[4]), out.torque().z(w[5]);
}

estimation::ImuReading imuReading(const msg::RobotState& s) {
  estimation::ImuReading r;
  const auto& o = s.imu_orientation();
  r.orientation = Eigen::Quaterniond(o.w(), o.x(), o.y(), o.z());
  const auto& w = s.imu_angular_velocity();
  r.angular_velocity = Eigen::Vector3d(w.x(), w.y(), w.z());
  const auto& a = s.imu_linear_acceleration();
  r.linear_acceleration = Eigen::Vector3d(a.x(), a.y(), a.z());
  return r;
}

}  // namespace passid::wbc_messages
