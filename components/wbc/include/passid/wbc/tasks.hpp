// The concrete motion tasks of Table I: SE(3) frame task, CoM, joint posture, angular momentum.
#pragma once

#include "passid/dynamics/spatial.hpp"
#include "passid/wbc/motion_task.hpp"

namespace passid::wbc {

/// SE(3) task on a frame (eq. 3-4), in world axes at the frame origin: e = [p - p*;
/// log3(R R*^T)], edot = [pdot - pdot*; w - w*]; used for feet, waist (angular mask), hand and
/// the contacts' motion.
class SE3Task : public MotionTask {
 public:
  SE3Task(std::string name, const dynamics::Model& model, int frame);
  int frame() const { return frame_; }

  void setReference(const dynamics::SE3& placement,
                    const dynamics::Vector6& velocity = dynamics::Vector6::Zero(),
                    const dynamics::Vector6& acceleration = dynamics::Vector6::Zero());
  const dynamics::SE3& referencePlacement() const { return ref_; }

  void compute(const dynamics::Model& model, const dynamics::Data& data, const Eigen::VectorXd& q,
               const Eigen::VectorXd& v, MotionRows rows) override;

 private:
  int frame_;
  dynamics::SE3 ref_;
  dynamics::Vector6 ref_vel_ = dynamics::Vector6::Zero(), ref_acc_ = dynamics::Vector6::Zero();
  dynamics::Matrix6X J6_;
};

/// Centre-of-mass task: e = c - c*, J = Jcom, drift = Jcom_dot v.
class ComTask : public MotionTask {
 public:
  explicit ComTask(std::string name = "com");
  void setReference(const dynamics::Vector3& position,
                    const dynamics::Vector3& velocity = dynamics::Vector3::Zero(),
                    const dynamics::Vector3& acceleration = dynamics::Vector3::Zero());
  const dynamics::Vector3& referencePosition() const { return pos_; }
  void compute(const dynamics::Model& model, const dynamics::Data& data, const Eigen::VectorXd& q,
               const Eigen::VectorXd& v, MotionRows rows) override;

 private:
  dynamics::Vector3 pos_ = dynamics::Vector3::Zero(), vel_ = dynamics::Vector3::Zero(),
                    acc_ = dynamics::Vector3::Zero();
};

/// Joint posture task on the nj actuated joints (maskable): e = q_j - q_j*.
class PostureTask : public MotionTask {
 public:
  PostureTask(std::string name, const dynamics::Model& model);
  /// Joint positions (size nj) with optional joint velocities and accelerations (size nj, or
  /// empty for zero); throws std::invalid_argument on a wrong size.
  void setReference(const Eigen::VectorXd& q_joints,
                    const Eigen::VectorXd& v_joints = Eigen::VectorXd(),
                    const Eigen::VectorXd& a_joints = Eigen::VectorXd());
  const Eigen::VectorXd& reference() const { return ref_; }
  int selectedCoordinate(int k) const override { return 6 + rowIndex()[k]; }
  void compute(const dynamics::Model& model, const dynamics::Data& data, const Eigen::VectorXd& q,
               const Eigen::VectorXd& v, MotionRows rows) override;

 private:
  Eigen::VectorXd ref_, ref_vel_, ref_acc_;
};

/// Angular-momentum task (eq. 5): kdot = kdot* + Kp (k* - k) with k from Ag and its rate from
/// dAg v. It has no position error: e = 0 and edot = k - k*, and its Kp acts as the damping
/// gain on edot (so the tank sees it as pure damping; Table II's Kd is not used by eq. 5).
class AngularMomentumTask : public MotionTask {
 public:
  explicit AngularMomentumTask(std::string name = "angular_momentum");
  void setReference(const dynamics::Vector3& k = dynamics::Vector3::Zero(),
                    const dynamics::Vector3& k_dot = dynamics::Vector3::Zero());
  void compute(const dynamics::Model& model, const dynamics::Data& data, const Eigen::VectorXd& q,
               const Eigen::VectorXd& v, MotionRows rows) override;
  /// Eq. 5's single gain, stored as the task's Kd (see the class comment).
  void setGain(double kp);

 private:
  dynamics::Vector3 k_ = dynamics::Vector3::Zero(), k_dot_ = dynamics::Vector3::Zero();
};

}  // namespace passid::wbc
