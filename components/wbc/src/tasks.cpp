// SE(3), CoM, posture and angular-momentum tasks: errors, Jacobians and drifts (eq. 3-5).
#include "passid/wbc/tasks.hpp"

#include <stdexcept>
#include <string>

#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/kinematics.hpp"

namespace passid::wbc {

using namespace passid::dynamics;

namespace {
/// Copies the masked rows of a full-size quantity into out.
template <typename Full, typename Out>
void gatherRows(const std::vector<int>& idx, const Full& full, Out&& out) {
  for (std::size_t k = 0; k < idx.size(); ++k) out.row(k) = full.row(idx[k]);
}
}  // namespace

SE3Task::SE3Task(std::string name, const Model& model, int frame)
    : MotionTask(std::move(name), 6), frame_(frame), J6_(Matrix6X::Zero(6, model.nv)) {}

void SE3Task::setReference(const SE3& placement, const Vector6& velocity,
                           const Vector6& acceleration) {
  ref_ = placement;
  ref_vel_ = velocity;
  ref_acc_ = acceleration;
}

void SE3Task::compute(const Model& model, const Data& data, const Eigen::VectorXd&,
                      const Eigen::VectorXd&, MotionRows rows) {
  const SE3& M = data.oMf[frame_];
  Vector6 e, e_dot;
  e << M.p - ref_.p, log3(M.R * ref_.R.transpose());
  e_dot =
      frameVelocity(model, data, frame_, ReferenceFrame::LocalWorldAligned).toVector() - ref_vel_;
  const Vector6 drift =
      frameDrift(model, data, frame_, ReferenceFrame::LocalWorldAligned).toVector();
  frameJacobian(model, data, frame_, ReferenceFrame::LocalWorldAligned, J6_);
  const auto& idx = rowIndex();
  gatherRows(idx, J6_, rows.J);
  gatherRows(idx, drift, rows.drift);
  gatherRows(idx, e, rows.e);
  gatherRows(idx, e_dot, rows.e_dot);
  gatherRows(idx, ref_vel_, rows.xd_ref);
  gatherRows(idx, ref_acc_, rows.xdd_ref);
}

ComTask::ComTask(std::string name) : MotionTask(std::move(name), 3) {}

void ComTask::setReference(const Vector3& position, const Vector3& velocity,
                           const Vector3& acceleration) {
  pos_ = position;
  vel_ = velocity;
  acc_ = acceleration;
}

void ComTask::compute(const Model&, const Data& data, const Eigen::VectorXd&,
                      const Eigen::VectorXd&, MotionRows rows) {
  const auto& idx = rowIndex();
  gatherRows(idx, data.Jcom, rows.J);
  gatherRows(idx, data.acom_drift, rows.drift);
  gatherRows(idx, Vector3(data.com - pos_), rows.e);
  gatherRows(idx, Vector3(data.vcom - vel_), rows.e_dot);
  gatherRows(idx, vel_, rows.xd_ref);
  gatherRows(idx, acc_, rows.xdd_ref);
}

PostureTask::PostureTask(std::string name, const Model& model)
    : MotionTask(std::move(name), model.nj),
      ref_(Eigen::VectorXd::Zero(model.nj)),
      ref_vel_(Eigen::VectorXd::Zero(model.nj)),
      ref_acc_(Eigen::VectorXd::Zero(model.nj)) {}

void PostureTask::setReference(const Eigen::VectorXd& q_joints, const Eigen::VectorXd& v_joints,
                               const Eigen::VectorXd& a_joints) {
  const int nj = fullDim();
  auto check = [&](const Eigen::VectorXd& x, const char* what, bool may_be_empty) {
    if ((x.size() != nj && !(may_be_empty && x.size() == 0)) || !x.allFinite())
      throw std::invalid_argument("task '" + name() + "': reference " + what + " has " +
                                  std::to_string(x.size()) + " entries (or a non-finite one), " +
                                  "expected " + std::to_string(nj) + " finite values");
  };
  check(q_joints, "position", false);
  check(v_joints, "velocity", true);
  check(a_joints, "acceleration", true);
  ref_ = q_joints;
  if (v_joints.size() == 0)
    ref_vel_.setZero();
  else
    ref_vel_ = v_joints;
  if (a_joints.size() == 0)
    ref_acc_.setZero();
  else
    ref_acc_ = a_joints;
}

void PostureTask::compute(const Model& model, const Data&, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v, MotionRows rows) {
  const auto& idx = rowIndex();
  rows.J.setZero();
  rows.drift.setZero();
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const int j = idx[k];
    rows.J(k, 6 + j) = 1.0;
    rows.e[k] = q[7 + j] - ref_[j];
    rows.e_dot[k] = v[6 + j] - ref_vel_[j];
    rows.xd_ref[k] = ref_vel_[j];
    rows.xdd_ref[k] = ref_acc_[j];
  }
  (void)model;
}

AngularMomentumTask::AngularMomentumTask(std::string name) : MotionTask(std::move(name), 3) {}

void AngularMomentumTask::setReference(const Vector3& k, const Vector3& k_dot) {
  k_ = k;
  k_dot_ = k_dot;
}

void AngularMomentumTask::setGain(double kp) {
  setGains(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Constant(3, kp));
}

void AngularMomentumTask::compute(const Model&, const Data& data, const Eigen::VectorXd&,
                                  const Eigen::VectorXd&, MotionRows rows) {
  const auto& idx = rowIndex();
  gatherRows(idx, data.Ag.bottomRows<3>(), rows.J);
  gatherRows(idx, data.dAg_v.tail<3>(), rows.drift);
  rows.e.setZero();
  gatherRows(idx, Vector3(data.hg.tail<3>() - k_), rows.e_dot);
  gatherRows(idx, k_, rows.xd_ref);
  gatherRows(idx, k_dot_, rows.xdd_ref);
}

}  // namespace passid::wbc
