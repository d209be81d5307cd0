// RobotState / JointCommand <-> passid's q, v, tau vectors, with the size and finiteness checks.
#pragma once

#include <Eigen/Core>
#include <string>

#include "passid/dynamics/spatial.hpp"
#include "passid/estimation/base_estimator.hpp"
#include "passid_msgs/Robot.h"

namespace passid::wbc_messages {

/// q = [base position, quaternion xyzw, joints], v = [base linear, base angular (base frame),
/// joint rates] from a state of nj joints. Returns "" or why the state is unusable (joint count,
/// non-finite value), never throws, never allocates (q, v sized by the caller: 7+nj, 6+nj).
/// Without `ground_truth_base` the state's base fields are not read (q[0..6] and v[0..5] are set
/// to NaN): what a controller that estimates its base gets.
std::string stateToVectors(const msg::RobotState& state, int nj, Eigen::Ref<Eigen::VectorXd> q,
                           Eigen::Ref<Eigen::VectorXd> v, bool ground_truth_base = true);
/// Why a received state cannot be data, or nullptr when it can: a joint count beyond the
/// arrays, or a non-finite time, base, joint, torque, wrench or IMU value (static text).
const char* stateProblem(const msg::RobotState& state);

/// A base pose and twist (q[0..6]: position, quaternion xyzw; v[0..5]: base-frame linear,
/// angular velocity) into the four base fields of a message (RobotState's, ControllerStatus's).
void setBase(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
             msg::Vector3& position, msg::Quaternion& orientation, msg::Vector3& linear,
             msg::Vector3& angular);
/// The inverse: q[0..6], v[0..5] from the four fields (the rest of q, v untouched).
void readBase(const msg::Vector3& position, const msg::Quaternion& orientation,
              const msg::Vector3& linear, const msg::Vector3& angular,
              Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v);
/// The inverse (for the plant's side).
void vectorsToState(const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, msg::RobotState& state);
/// Wrench i of the state as [force; torque].
dynamics::Vector6 wrench(const msg::RobotState& state, int i);
void setWrench(msg::Wrench& out, const dynamics::Vector6& w);
/// The state's IMU fields.
estimation::ImuReading imuReading(const msg::RobotState& state);

}  // namespace passid::wbc_messages
