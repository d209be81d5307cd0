// A light plant for closed-loop tests: TALOS with both soles rigidly held (constrained forward
// dynamics of components/dynamics), semi-implicit Euler at 1 kHz.
#pragma once

#include <Eigen/Cholesky>

#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/rnea.hpp"

namespace passid::wbc::testing {

class RigidContactPlant {
 public:
  RigidContactPlant(const dynamics::Model& model, const Eigen::VectorXd& q0,
                    const std::vector<std::string>& feet)
      : model_(model), data_(model), q_(q0), v_(Eigen::VectorXd::Zero(model.nv)) {
    dynamics::forwardKinematics(model_, data_, q_);
    for (const auto& f : feet) {
      frames_.push_back(model.requireFrame(f));
      anchors_.push_back(dynamics::framePlacement(model_, data_, frames_.back()));
    }
    const int nc = 6 * static_cast<int>(frames_.size());
    Jc_ = Eigen::MatrixXd::Zero(nc, model.nv);
    rhs_c_ = Eigen::VectorXd::Zero(nc);
  }

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  /// Contact wrenches (local frames) of the last step, 6 per foot.
  const Eigen::VectorXd& contactForces() const { return lambda_; }

  /// One step under joint torques tau (nj).
  void step(const Eigen::VectorXd& tau, double dt) {
    using namespace passid::dynamics;
    forwardKinematics(model_, data_, q_, v_);
    computeJointJacobians(model_, data_);
    Matrix6X J(6, model_.nv);
    for (std::size_t k = 0; k < frames_.size(); ++k) {
      frameJacobian(model_, data_, frames_[k], ReferenceFrame::Local, J);
      Jc_.middleRows<6>(6 * k) = J;
      const Motion drift = frameDrift(model_, data_, frames_[k], ReferenceFrame::Local);
      const Motion vel = frameVelocity(model_, data_, frames_[k], ReferenceFrame::Local);
      const SE3 M = framePlacement(model_, data_, frames_[k]);
      const Motion err = log6(anchors_[k].inverse() * M);  // drift correction (Baumgarte)
      rhs_c_.segment<6>(6 * k) =
          -drift.toVector() - 2.0 * kStab * vel.toVector() - kStab * kStab * err.toVector();
    }
    nonLinearEffects(model_, data_, q_, v_);
    crba(model_, data_, q_);
    Eigen::VectorXd generalized = -data_.nle;
    generalized.tail(model_.nj) += tau;
    Eigen::LLT<Eigen::MatrixXd> llt(data_.M);
    const Eigen::MatrixXd MinvJt = llt.solve(Jc_.transpose());
    const Eigen::VectorXd a_free = llt.solve(generalized);
    const Eigen::MatrixXd S = Jc_ * MinvJt;
    lambda_ = S.ldlt().solve(rhs_c_ - Jc_ * a_free);
    const Eigen::VectorXd a = a_free + MinvJt * lambda_;
    v_ += dt * a;
    Eigen::VectorXd q_next(model_.nq);
    integrate(model_, q_, v_, dt, q_next);
    q_ = q_next;
  }

 private:
  static constexpr double kStab = 20.0;
  const dynamics::Model& model_;
  dynamics::Data data_;
  Eigen::VectorXd q_, v_, lambda_;
  std::vector<int> frames_;
  std::vector<dynamics::SE3> anchors_;
  Eigen::MatrixXd Jc_;
  Eigen::VectorXd rhs_c_;
};

}  // namespace passid::wbc::testing
