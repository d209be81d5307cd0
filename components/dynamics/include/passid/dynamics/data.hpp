// Data: the preallocated workspace that every dynamics algorithm reads and writes.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// All buffers are sized once from the Model; algorithms never allocate after that.
struct Data {
  explicit Data(const Model& model);

  // Per body (nbodies).
  std::vector<SE3> liMi;      ///< parent body -> body
  std::vector<SE3> oMi;       ///< world -> body
  std::vector<Motion> v;      ///< body twist in the body frame
  std::vector<Motion> a;      ///< body spatial acceleration in the body frame (drift when a = 0)
  std::vector<Motion> a_gf;   ///< acceleration with gravity folded in (RNEA workspace)
  std::vector<Force> f;       ///< body wrench (RNEA workspace)
  std::vector<Motion> S;      ///< joint twist axes, world axes at the base origin (CRBA)
  std::vector<Inertia> Ycrb;  ///< subtree inertia, world axes at the base origin (CRBA)

  // Per frame.
  std::vector<SE3> oMf;  ///< world -> frame (updateFramePlacements)

  Eigen::MatrixXd M;                ///< joint-space inertia matrix (crba), full symmetric
  Eigen::VectorXd nle;              ///< nonlinear effects h(q, v) = C(q, v) v + g(q)
  Eigen::VectorXd g;                ///< generalized gravity g(q)
  Eigen::VectorXd tau;              ///< RNEA output
  Eigen::VectorXd ddq;              ///< forward dynamics output
  Eigen::VectorXd rhs;              ///< forward dynamics workspace
  Eigen::LLT<Eigen::MatrixXd> llt;  ///< Cholesky of M (forward dynamics)

  Matrix6X J;  ///< joint Jacobian, WORLD convention (computeJointJacobians)

  // Centroidal quantities, world-aligned axes at the centre of mass.
  Vector3 com = Vector3::Zero();
  Vector3 vcom = Vector3::Zero();
  Vector3 acom_drift = Vector3::Zero();  ///< com acceleration at a = 0 (Jcom_dot v)
  Matrix3X Jcom;                         ///< com Jacobian (3 x nv)
  Matrix6X Ag;                           ///< centroidal momentum matrix (6 x nv)
  Vector6 hg = Vector6::Zero();          ///< centroidal momentum [linear; angular] = Ag v
  Vector6 dAg_v = Vector6::Zero();       ///< d/dt(Ag) v
};

}  // namespace passid::dynamics
