// Goldfarb-Idnani factors J = L^{-T} Q and R (J^T N = [R; 0]) with Householder adds, Givens drops.
#pragma once

#include <Eigen/Core>

namespace passid::qp {

// For a reduced Hessian Hr = L L^T and q active normals N (columns), keeps an m x m matrix J and
// an upper-triangular R such that J^T Hr J = I and J^T N = [R; 0]. Then, for a new normal n with
// d = J^T n: the primal step direction is z = J2 d2 (J2: last m - q columns), the dual one is
// r = R^{-1} d1, and n^T z = |d2|^2. Buffers are sized by resize(); nothing allocates afterwards.
class ActiveSetFactor {
 public:
  void resize(int m);

  // Factor hr (overwritten) and reset to an empty active set. False if hr is not (numerically)
  // positive definite: a Cholesky pivot <= pd_tol * max diagonal.
  bool initialise(Eigen::MatrixXd& hr, int m, double pd_tol);

  int dim() const { return m_; }
  int active() const { return q_; }

  // d = J^T n, z = J2 d2, r = R^{-1} d1 (kept inside; z and r only with steps); returns |d2|^2
  // and sets |d|^2. With idx, n is known to be zero outside idx[0..nnz) (sparse reduced normal).
  double project(const Eigen::VectorXd& n, double& dnorm2, bool steps = true,
                 const int* idx = nullptr, int nnz = 0);
  const Eigen::VectorXd& z() const { return z_; }
  const Eigen::VectorXd& r() const { return r_; }

  // Append the normal last passed to project() (requires |d2| > 0).
  void add();
  // Remove active column k (0 <= k < active()).
  void drop(int k);

  // y = -J J^T gr (minimiser without active constraints).
  void unconstrainedMinimiser(const Eigen::VectorXd& gr, Eigen::VectorXd& y);
  // For slacks s of the active rows at y (n_i^T y - b_i), computes the step dy that makes all
  // active rows tight while staying a minimiser on their manifold, and the multipliers u.
  void equalityStep(const Eigen::VectorXd& s, Eigen::VectorXd& dy, Eigen::VectorXd& u);

 private:
  int m_ = 0, q_ = 0, cap_ = 0;
  bool z_valid_ = false;  // z_ = J2 d2 of the last project() (add() then reuses it)
  Eigen::MatrixXd j_, r_mat_;
  Eigen::VectorXd d_, z_, r_, w_, v_;
};

}  // namespace passid::qp
