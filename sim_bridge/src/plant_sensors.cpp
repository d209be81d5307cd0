// The plant's sensors: contact wrenches from the manifolds' impulses, F/T, IMU, joints, falls.
#include <Eigen/Geometry>
#include <sstream>

#include "passid/dynamics/kinematics.hpp"
#include "passid/sim_bridge/bullet_conversions.hpp"
#include "plant_internal.hpp"

namespace passid::sim_bridge {

namespace {
/// A robot child shape closer than this to the ground touches it (fall detection) [m].
constexpr double kTouchDistance = 1e-3;
}  // namespace

void Plant::readContacts() {
  for (auto& w : ft_world_) w.setZero();
  total_contact_.setZero();
  contact_points_ = 0;
  ground_touch_frame_ = -1;
  const double inv_dt = 1.0 / config_.time_step;
  const int nm = bt_->dispatcher.getNumManifolds();
  for (int i = 0; i < nm; ++i) {
    const btPersistentManifold* m = bt_->dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const int side =
        a->getUserIndex2() == kTagRobot ? 0 : (b->getUserIndex2() == kTagRobot ? 1 : -1);
    if (side < 0) continue;
    const btCollisionObject* robot = side == 0 ? a : b;
    const btCollisionObject* other = side == 0 ? b : a;
    const Collider& c = *colliders_[robot->getUserIndex()];
    const bool ground = other->getUserIndex2() == kTagGround;
    const int nchildren = static_cast<int>(c.child_link.size());
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      if (p.getDistance() > m->getContactProcessingThreshold()) continue;  // not solved
      ++contact_points_;
      int child = side == 0 ? p.m_index0 : p.m_index1;
      if (child < 0 || child >= nchildren) child = nchildren == 1 ? 0 : -1;
      if (ground && child >= 0 && !c.child_allowed[child] && p.getDistance() < kTouchDistance)
        ground_touch_frame_ = c.child_link[child];
      // The solver's impulses act on body 0 along +normal (normal on B points to A) and the
      // friction directions, on body 1 opposite.
      btVector3 impulse = p.m_normalWorldOnB * p.m_appliedImpulse +
                          p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                          p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2;
      if (side == 1) impulse = -impulse;
      const Eigen::Vector3d f = toEigen(impulse) * inv_dt;
      const Eigen::Vector3d at =
          toEigen(side == 0 ? p.getPositionWorldOnA() : p.getPositionWorldOnB());
      Vector6 w;
      w << f, at.cross(f);
      total_contact_ += w;
      if (child < 0) continue;
      for (std::uint32_t bits = c.child_ft[child], s = 0; bits != 0; bits >>= 1, ++s)
        if (bits & 1u) ft_world_[s] += w;
    }
  }
}

void Plant::readSensors(bool first) {
  const int nj = model_.nj;
  const NoiseConfig& nc = config_.noise;
  Noise& rng = *noise_;
  dynamics::forwardKinematics(model_, data_, q_, v_);
  readings_.time = time_;
  for (int j = 0; j < nj; ++j) {
    sensed_q_[j] = q_[7 + j] + rng.sample(nc.joint_position);
    sensed_v_[j] = v_[6 + j] + rng.sample(nc.joint_velocity);
    readings_.joint_torque[j] = tau_applied_[j] + rng.sample(nc.joint_torque);
  }
  // the encoders: resolution, and the velocity from the measured positions when so configured
  if (first) encoders_->reset(sensed_q_);
  encoders_->measure(sensed_q_, sensed_v_, readings_.joint_position, readings_.joint_velocity);
  for (std::size_t i = 0; i < ft_frames_.size(); ++i) {
    const dynamics::SE3 oMf = dynamics::framePlacement(model_, data_, ft_frames_[i]);
    const Eigen::Vector3d f = ft_world_[i].head<3>();
    const Eigen::Vector3d n = ft_world_[i].tail<3>() - oMf.p.cross(f);
    ft_truth_[i] << oMf.R.transpose() * f, oMf.R.transpose() * n;
    Vector6& r = readings_.force_torque[i];
    for (int k = 0; k < 3; ++k) r[k] = ft_truth_[i][k] + rng.sample(nc.ft_force);
    for (int k = 3; k < 6; ++k) r[k] = ft_truth_[i][k] + rng.sample(nc.ft_torque);
  }
  // IMU: orientation and gyro from the frame; the accelerometer's specific force from the
  // change of the frame origin's world velocity over the step (at rest after a reset).
  const dynamics::SE3 oMi = dynamics::framePlacement(model_, data_, imu_frame_);
  const dynamics::Motion twist =
      dynamics::frameVelocity(model_, data_, imu_frame_, dynamics::ReferenceFrame::Local);
  const Eigen::Vector3d vel = oMi.R * twist.linear;
  const Eigen::Vector3d acc = first
                                  ? Eigen::Vector3d::Zero()
                                  : Eigen::Vector3d((vel - imu_velocity_prev_) / config_.time_step);
  imu_velocity_prev_ = vel;
  Eigen::Vector3d tilt;
  for (int k = 0; k < 3; ++k) tilt[k] = rng.sample(nc.imu_orientation);
  const double angle = tilt.norm();
  const Eigen::Quaterniond dq = angle > 0.0
                                    ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, tilt / angle))
                                    : Eigen::Quaterniond::Identity();
  readings_.imu_orientation = (Eigen::Quaterniond(oMi.R) * dq).normalized();
  readings_.imu_angular_velocity = twist.angular;
  readings_.imu_linear_acceleration = oMi.R.transpose() * (acc - config_.gravity);
  for (int k = 0; k < 3; ++k) {
    readings_.imu_angular_velocity[k] += rng.sample(nc.imu_angular_velocity);
    readings_.imu_linear_acceleration[k] += rng.sample(nc.imu_linear_acceleration);
  }
}

void Plant::checkFall() {
  if (fall_) return;
  const double height = q_[2] - config_.ground.height;
  const bool low = config_.ground.enabled && height < config_.fall.base_height_min;
  if (!low && ground_touch_frame_ < 0) return;
  std::ostringstream reason;  // only when it happens: no per-step allocation
  if (low)
    reason << "base height " << height << " m is below " << config_.fall.base_height_min << " m";
  else
    reason << "link '" << model_.frames[ground_touch_frame_].name << "' touches the ground";
  fall_ = FallEvent{time_, reason.str()};
  if (fall_callback_) fall_callback_(*fall_);
}

}  // namespace passid::sim_bridge
