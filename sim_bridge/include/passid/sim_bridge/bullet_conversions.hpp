// Conversions between Eigen (passid::dynamics) and Bullet's LinearMath types, in double.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "passid/sim_bridge/bullet_precision.hpp"

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

namespace passid::sim_bridge {

inline btVector3 toBt(const Eigen::Vector3d& x) {
  return btVector3(x.x(), x.y(), x.z());
}
inline Eigen::Vector3d toEigen(const btVector3& x) {
  return Eigen::Vector3d(x.x(), x.y(), x.z());
}

/// The Bullet quaternion of the rotation matrix R (Bullet: btMatrix3x3(q) == R).
inline btQuaternion toBtQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

/// The rotation matrix of a (not necessarily unit) Bullet quaternion.
inline Eigen::Matrix3d toRotation(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
}

inline Eigen::Matrix3d toEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = m[r][c];
  return R;
}

}  // namespace passid::sim_bridge
