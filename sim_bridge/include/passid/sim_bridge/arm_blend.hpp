// The plant's torque source between its posture hold and the controller: arm and disarm as a
// linear blend of the two torques over a ramp time.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace passid::sim_bridge {

/// The hold while disarmed: per joint a spring to the posture where the hold began, saturated at
/// the joint's effort limit e, and a damper: tau = clamp(Kp (q_hold - q), -e, e) - Kd qdot with
/// Kp = e / kAngle and Kd = e * kDampingTime (README.md, "Arm and disarm": passive, model-free).
struct PostureHold {
  static constexpr double kAngle = 0.1;         ///< rad of error at which the spring gives e
  static constexpr double kDampingTime = 0.05;  ///< s

  /// tau (nj) at joint positions q and rates qdot (nj each).
  static void torque(const Eigen::VectorXd& q_hold, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qdot, const Eigen::VectorXd& effort,
                     Eigen::VectorXd& tau) {
    for (int i = 0; i < tau.size(); ++i)
      tau[i] = std::clamp(effort[i] / kAngle * (q_hold[i] - q[i]), -effort[i], effort[i]) -
               effort[i] * kDampingTime * qdot[i];
  }
};

class ArmBlend {
 public:
  /// armed: the controller's torque at once (weight 1), else the hold's (weight 0).
  ArmBlend(bool armed, double ramp_s) : target_(armed), weight_(armed ? 1.0 : 0.0), ramp_(ramp_s) {}

  /// Arms (true) or disarms: the weight ramps toward 1 or 0 from where it is, at 1 / ramp per s.
  void request(bool armed) { target_ = armed; }
  bool target() const { return target_; }
  void setRamp(double ramp_s) { ramp_ = ramp_s; }
  double ramp() const { return ramp_; }
  double weight() const { return weight_; }
  /// True while the weight is between its ends.
  bool ramping() const { return weight_ != (target_ ? 1.0 : 0.0); }

  /// The controller's weight for a step of dt (the weight after advancing by dt).
  double advance(double dt) {
    if (ramp_ <= 0.0) return weight_ = target_ ? 1.0 : 0.0;
    const double step = dt / ramp_;
    weight_ = target_ ? std::min(1.0, weight_ + step) : std::max(0.0, weight_ - step);
    return weight_;
  }

  /// out = w controller + (1 - w) hold; at w = 0 exactly the hold (a command is never applied),
  /// at w = 1 exactly the controller's.
  static void blend(double w, const Eigen::VectorXd& controller, const Eigen::VectorXd& hold,
                    Eigen::VectorXd& out) {
    if (w >= 1.0)
      out = controller;
    else if (w <= 0.0)
      out = hold;
    else
      out = w * controller + (1.0 - w) * hold;
  }

 private:
  bool target_;
  double weight_;
  double ramp_;
};

}  // namespace passid::sim_bridge
