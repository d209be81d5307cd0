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
    readBase(s.base_position(), s.base_orientation(), s.base_linear_velocity(),
             s.base_angular_velocity(), q, v);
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

const char* stateProblem(const msg::RobotState& s) {
  using std::isfinite;
  if (s.nj() > s.q().size()) return "joint count beyond the arrays";
  if (s.n_wrenches() > s.wrench().size()) return "wrench count beyond the array";
  auto finite3 = [](const msg::Vector3& x) {
    return isfinite(x.x()) && isfinite(x.y()) && isfinite(x.z());
  };
  auto finite4 = [](const msg::Quaternion& x) {
    return isfinite(x.x()) && isfinite(x.y()) && isfinite(x.z()) && isfinite(x.w());
  };
  if (!isfinite(s.t())) return "non-finite time";
  if (!finite3(s.base_position()) || !finite4(s.base_orientation()) ||
      !finite3(s.base_linear_velocity()) || !finite3(s.base_angular_velocity()))
    return "non-finite base";
  for (std::size_t i = 0; i < s.nj(); ++i)
    if (!isfinite(s.q()[i]) || !isfinite(s.v()[i]) || !isfinite(s.tau()[i]))
      return "non-finite joint value";
  for (std::size_t i = 0; i < s.n_wrenches(); ++i)
    if (!finite3(s.wrench()[i].force()) || !finite3(s.wrench()[i].torque()))
      return "non-finite wrench";
  if (!finite4(s.imu_orientation()) || !finite3(s.imu_angular_velocity()) ||
      !finite3(s.imu_linear_acceleration()))
    return "non-finite IMU value";
  return nullptr;
}

void setBase(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
             msg::Vector3& position, msg::Quaternion& orientation, msg::Vector3& linear,
             msg::Vector3& angular) {
  position.x(q[0]), position.y(q[1]), position.z(q[2]);
  orientation.x(q[3]), orientation.y(q[4]), orientation.z(q[5]), orientation.w(q[6]);
  linear.x(v[0]), linear.y(v[1]), linear.z(v[2]);
  angular.x(v[3]), angular.y(v[4]), angular.z(v[5]);
}

void readBase(const msg::Vector3& position, const msg::Quaternion& orientation,
              const msg::Vector3& linear, const msg::Vector3& angular,
              Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) {
  q[0] = position.x(), q[1] = position.y(), q[2] = position.z();
  q[3] = orientation.x(), q[4] = orientation.y(), q[5] = orientation.z(), q[6] = orientation.w();
  v[0] = linear.x(), v[1] = linear.y(), v[2] = linear.z();
  v[3] = angular.x(), v[4] = angular.y(), v[5] = angular.z();
}

void vectorsToState(const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, msg::RobotState& s) {
  const int nj = static_cast<int>(q.size()) - 7;
  s.nj(static_cast<uint16_t>(nj));
  setBase(q, v, s.base_position(), s.base_orientation(), s.base_linear_velocity(),
          s.base_angular_velocity());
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
