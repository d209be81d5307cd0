// Rectangular (or point) plane contact (Sec. III-A, eq. 7): vertex forces, friction, ramps.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "passid/wbc/tasks.hpp"

namespace passid::wbc {

/// What a contact is made of. The contact frame's z axis is the contact normal (pointing
/// into the robot); forces are 3D at each vertex, in the contact frame.
struct ContactConfig {
  std::string name;
  std::string frame;
  Eigen::Matrix3Xd vertices;  ///< vertex positions in the contact frame (3 x nvert)
  double mu = 0.3;            ///< friction coefficient of the linearised cones
  double min_normal_force = 0.0;
  double max_normal_force = 1500.0;
  double weight = 100.0;  ///< weight of the contact's motion task (Table I)
  double kp = 30.0;       ///< Table II; kd = 2 sqrt(kp) unless set
  double kd = -1.0;
};

/// A contact slot: its force variables are always in the QP; while inactive, its total normal
/// force is bounded to 0 (so every vertex force is 0 through the cones), and a release ramps
/// the upper bound to 0 before the contact becomes inactive.
class Contact {
 public:
  enum class State { Inactive, Active, Releasing };

  Contact(const ContactConfig& config, const dynamics::Model& model);

  const std::string& name() const { return config_.name; }
  const ContactConfig& config() const { return config_; }
  int frame() const { return frame_; }
  int numVertices() const { return static_cast<int>(config_.vertices.cols()); }
  int numForces() const { return 3 * numVertices(); }
  State state() const { return state_; }
  bool inQp() const { return state_ != State::Inactive; }

  /// Force generator T (6 x 3 nvert): contact wrench [f; n] in the contact frame = T f.
  const Eigen::MatrixXd& generator() const { return T_; }
  SE3Task& motionTask() { return task_; }
  const SE3Task& motionTask() const { return task_; }

  /// Holds the contact at `placement` (usually the frame's current placement).
  void activate(const dynamics::SE3& placement);
  /// Starts ramping the maximum normal force linearly from its current value to 0 over
  /// `duration` from time t (a repeated release continues from the current bound).
  void release(double t, double duration);
  /// The ramp advances at `rate` x the time passed (a paced plan's rate, wbc::Pace; release()
  /// sets 1: the controller's time). 0 holds the bound.
  void setReleaseRate(double rate) { release_rate_ = rate; }
  /// Advances the ramp; returns true when the release ended at this call (contact now inactive).
  bool update(double t);
  /// Current bounds of the total normal force.
  double maxNormalForce() const { return max_now_; }
  double minNormalForce() const { return state_ == State::Active ? config_.min_normal_force : 0.0; }

  /// Number of inequality rows (4 per vertex for the cones, 1 for the normal force).
  int numRows() const { return 4 * numVertices() + 1; }
  /// Writes the cone and normal rows over this contact's force block (rows x 3 nvert).
  void writeRows(Eigen::Ref<Eigen::MatrixXd> C, Eigen::Ref<Eigen::VectorXd> l,
                 Eigen::Ref<Eigen::VectorXd> u) const;

 private:
  ContactConfig config_;
  int frame_;
  Eigen::MatrixXd T_;
  SE3Task task_;
  State state_ = State::Inactive;
  double max_now_ = 0.0, release_from_ = 0.0, release_duration_ = 0.0;
  double release_progress_ = 0.0, release_t_last_ = 0.0, release_rate_ = 1.0;
};

}  // namespace passid::wbc
