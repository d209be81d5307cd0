// BaseEstimator: IMU attitude moved to the base, and complementary filters of the IMU point's
// position and velocity (leg kinematics below the crossover, accelerometer above it).
#include "passid/estimation/base_estimator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "passid/dynamics/kinematics.hpp"

namespace passid::estimation {
namespace {

/// The gain of a first-order complementary filter of crossover f [Hz] over a step dt.
double blend(double f, double dt) {
  return 1.0 - std::exp(-2.0 * M_PI * f * dt);
}

}  // namespace

BaseEstimator::BaseEstimator(const dynamics::Model& model, EstimatorSettings settings,
                             const std::vector<std::string>& sensors)
    : model_(model), settings_(std::move(settings)), data_(model) {
  imu_frame_ = model_.requireFrame(settings_.imu_frame);  // ModelError naming a missing frame
  for (const FootSettings& f : settings_.feet) {
    Foot foot;
    foot.frame = model_.requireFrame(f.frame);
    for (std::size_t k = 0; k < sensors.size(); ++k)
      if (sensors[k] == f.sensor) foot.sensor = static_cast<int>(k);
    if (foot.sensor < 0)
      throw std::runtime_error("estimator: the robot has no F/T sensor '" + f.sensor + "'");
    feet_.push_back(foot);
  }
  q_rel_ = Eigen::VectorXd::Zero(model_.nq);
  q_rel_[6] = 1.0;
  v_rel_ = Eigen::VectorXd::Zero(model_.nv);
}

bool BaseEstimator::settled(const Foot& f) const {
  return f.contact_time >= settings_.anchor_settle_time;
}

int BaseEstimator::contactCount() const {
  int n = 0;
  for (const Foot& f : feet_) n += f.contact ? 1 : 0;
  return n;
}

void BaseEstimator::relativeKinematics(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  const int nj = model_.nj;
  q_rel_.tail(nj) = q.tail(nj);
  v_rel_.tail(nj) = v.tail(nj);
  dynamics::forwardKinematics(model_, data_, q_rel_, v_rel_);
  using dynamics::ReferenceFrame;
  bMi_ = dynamics::framePlacement(model_, data_, imu_frame_);
  const dynamics::Motion vi =
      dynamics::frameVelocity(model_, data_, imu_frame_, ReferenceFrame::LocalWorldAligned);
  imu_rate_rel_ = vi.linear;
  imu_omega_rel_ = vi.angular;
  for (Foot& f : feet_) {
    const dynamics::SE3 bMf = dynamics::framePlacement(model_, data_, f.frame);
    const dynamics::Motion vf =
        dynamics::frameVelocity(model_, data_, f.frame, ReferenceFrame::LocalWorldAligned);
    f.r = bMf.p - bMi_.p;            // base axes here; world axes after update() rotates it
    f.rdot = vf.linear - vi.linear;  // base axes
  }
}

void BaseEstimator::reset(const Eigen::Ref<const Eigen::VectorXd>& q0) {
  v_rel_.setZero();
  relativeKinematics(q0, v_rel_);
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(q0[6], q0[3], q0[4], q0[5]).normalized().toRotationMatrix();
  p_ = q0.head<3>() + R * bMi_.p;
  v_.setZero();
  for (Foot& f : feet_) {
    f.contact = true;
    f.contact_time = settings_.anchor_settle_time;  // settled
    f.anchor = p_ + R * f.r;
  }
  started_ = false;
  unsupported_time_ = 0.0;
}

bool BaseEstimator::update(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v,
                           const ImuReading& imu, const dynamics::Vector6* wrenches,
                           int n_wrenches) {
  const int nj = model_.nj;
  bool finite = std::isfinite(t) && q.tail(nj).allFinite() && v.tail(nj).allFinite() &&
                imu.orientation.coeffs().allFinite() && imu.angular_velocity.allFinite() &&
                imu.linear_acceleration.allFinite() && imu.orientation.norm() > 0.5;
  for (const Foot& f : feet_)
    finite = finite && f.sensor < n_wrenches && wrenches[f.sensor].allFinite();
  if (!finite) {
    q.head<7>().setConstant(std::numeric_limits<double>::quiet_NaN());
    v.head<6>().setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  relativeKinematics(q, v);
  // Attitude: R_wb = R_wi R_bi^T; omega_b = R_bi omega_i - omega_rel (the torso joints' part).
  const Eigen::Matrix3d R_wi = imu.orientation.normalized().toRotationMatrix();
  const Eigen::Matrix3d R = R_wi * bMi_.R.transpose();
  const Eigen::Vector3d omega_b = bMi_.R * imu.angular_velocity - imu_omega_rel_;
  const Eigen::Vector3d omega = R * omega_b;  // world axes
  // Prediction: the IMU point moves with the measured specific force plus gravity.
  const double dt = started_ ? t - t_last_ : 0.0;
  // a hole in the stream: one acceleration sample says nothing of it (no dead reckoning on it)
  const bool gap = dt > settings_.stream_gap;
  if (dt > 0.0 && !gap) {
    const Eigen::Vector3d a = R_wi * imu.linear_acceleration + settings_.gravity;
    p_ += v_ * dt + 0.5 * a * dt * dt;
    v_ += a * dt;
  } else if (gap) {
    p_ += v_ * dt;
  }
  // Contacts (hysteresis on the normal force); a touch-down anchors the sole where the
  // estimate puts it.
  bool any_settled = false;
  for (Foot& f : feet_) {
    const double fz = wrenches[f.sensor][2];
    f.r = R * f.r;
    if (f.contact && fz < settings_.contact_force_off) f.contact = false;
    if (!f.contact && fz > settings_.contact_force_on) {
      f.contact = true;
      f.contact_time = 0.0;
      f.anchor = p_ + f.r;
    } else if (f.contact) {
      f.contact_time += std::max(dt, 0.0);
    }
    any_settled = any_settled || (f.contact && settled(f));
  }
  // Measurement: the feet in contact stay at their anchors (the settled ones, when there are).
  const auto measures = [&](const Foot& f) { return f.contact && (settled(f) || !any_settled); };
  Eigen::Vector3d p_meas = Eigen::Vector3d::Zero(), v_meas = Eigen::Vector3d::Zero();
  double weight = 0.0;
  for (const Foot& f : feet_) {
    if (!measures(f)) continue;
    const double w = std::max(wrenches[f.sensor][2], settings_.contact_force_off);
    p_meas += w * (f.anchor - f.r);
    v_meas += w * (-omega.cross(f.r) - R * f.rdot);
    weight += w;
  }
  if (weight > 0.0 && dt > 0.0) {  // after a hole: the legs' measurement whole
    p_ += (gap ? 1.0 : blend(settings_.position_crossover, dt)) * (p_meas / weight - p_);
    v_ += (gap ? 1.0 : blend(settings_.velocity_crossover, dt)) * (v_meas / weight - v_);
  }
  unsupported_time_ = weight > 0.0 ? 0.0 : unsupported_time_ + std::max(dt, 0.0);
  // Settling feet: the anchor follows where the settled feet's kinematics put the sole (the
  // leg-to-leg chain, free of the accelerometer's impact transient), or the estimate when no
  // foot has settled (time constant settle / 10, so that a sole still flattening at the end of the
  // window leaves little; a touch-down starts there).
  const Eigen::Vector3d p_ref = any_settled && weight > 0.0 ? Eigen::Vector3d(p_meas / weight) : p_;
  const double k_anchor =
      dt > 0.0 ? 1.0 - std::exp(-10.0 * dt / settings_.anchor_settle_time) : 0.0;
  for (Foot& f : feet_) {
    if (!f.contact || settled(f)) continue;
    const double k = f.contact_time == 0.0 ? 1.0 : k_anchor;
    f.anchor += k * (p_ref + f.r - f.anchor);
  }
  started_ = true;
  t_last_ = t;
  // The base from the IMU point: p_b = p - R p_bi, v_b = v - omega x (R p_bi) - R pdot_bi.
  const Eigen::Vector3d lever = R * bMi_.p;
  q.head<3>() = p_ - lever;
  Eigen::Quaterniond quat(R);
  quat.normalize();
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();
  q[3] = quat.x(), q[4] = quat.y(), q[5] = quat.z(), q[6] = quat.w();
  v.head<3>() = R.transpose() * (v_ - omega.cross(lever) - R * imu_rate_rel_);
  v.segment<3>(3) = omega_b;
  return true;
}

}  // namespace passid::estimation
