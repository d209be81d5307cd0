// Cartesian force-contact task (eq. 6): PI+ law on the measured contact wrench, anti-windup.
#pragma once

#include <Eigen/Core>
#include <string>

#include "passid/dynamics/spatial.hpp"

namespace passid::wbc {

/// T_F^T F_F = F* + P_F e_f + I_F int e_f, e_f = F* - F_meas (eq. 6), on the wrench of one
/// contact in its frame (forces the environment applies on the robot). The integral is
/// clamped so that |I_F int e_f| <= windup_limit per component (anti-windup).
class ForceTask {
 public:
  ForceTask(std::string name, int contact_index);

  const std::string& name() const { return name_; }
  int contact() const { return contact_; }
  double weight() const { return weight_; }
  void setWeight(double w) { weight_ = w; }
  void setGains(const dynamics::Vector6& p, const dynamics::Vector6& i);
  const dynamics::Vector6& proportionalGain() const { return p_; }
  const dynamics::Vector6& integralGain() const { return i_; }
  void setWindupLimit(double limit) { windup_ = limit; }
  void setMask(const dynamics::Vector6& mask) { mask_ = mask; }
  const dynamics::Vector6& mask() const { return mask_; }

  void setReference(const dynamics::Vector6& wrench) { ref_ = wrench; }
  const dynamics::Vector6& reference() const { return ref_; }
  void setMeasurement(const dynamics::Vector6& wrench) { meas_ = wrench; }
  const dynamics::Vector6& measurement() const { return meas_; }
  void resetIntegral() { integral_.setZero(); }

  /// Advances the integral by dt and returns the reference wrench o_F of eq. 6.
  dynamics::Vector6 update(double dt);

 private:
  std::string name_;
  int contact_;
  double weight_ = 10.0, windup_ = 20.0;
  dynamics::Vector6 p_ = dynamics::Vector6::Constant(10.0), i_ = dynamics::Vector6::Constant(5.0);
  dynamics::Vector6 mask_ = dynamics::Vector6::Ones();
  dynamics::Vector6 ref_ = dynamics::Vector6::Zero(), meas_ = dynamics::Vector6::Zero();
  dynamics::Vector6 integral_ = dynamics::Vector6::Zero();
};

}  // namespace passid::wbc
