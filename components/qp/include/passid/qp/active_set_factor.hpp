// Goldfarb-Idnani factors in product form: Hr = L L^T, and the thin QR Q1 R of L^-1 N.
#pragma once

#include <Eigen/Core>

namespace passid::qp {

// For a reduced Hessian Hr = L L^T and q active normals N (columns), keeps L, an m x q matrix Q1
// with orthonormal columns and an upper-triangular R with L^-1 N = Q1 R. This is the
// Goldfarb-Idnani J = L^-T [Q1 Q2], J^T N = [R; 0], with J never formed: for a new normal n,
// b = L^-1 n, d1 = Q1^T b, the part b_perp = b - Q1 d1 outside range(Q1) (|b_perp| = |d2|), the
// primal step direction is z = J2 d2 = L^-T b_perp, the dual one r = R^-1 d1, and
// n^T z = |b_perp|^2. Buffers are sized by resize(); nothing allocates afterwards.
class ActiveSetFactor {
 public:
  void resize(int m);

  // Factor the top-left m x m block of hr (only its lower triangle is read; hr is not modified)
  // and reset to an empty active set. False if it is not (numerically) positive definite: a
  // Cholesky pivot L_ii^2 <= pd_tol * max diagonal.
  bool initialise(const Eigen::MatrixXd& hr, int m, double pd_tol);

  int dim() const { return m_; }
  int active() const { return q_; }

  // b = L^-1 n, d1 = Q1^T b, b_perp; with steps also z = L^-T b_perp and r = R^-1 d1. Returns
  // |d2|^2 = |b_perp|^2 and sets |d|^2 = |b|^2. With idx, n is known to be zero outside
  // idx[0..nnz) (a sparse reduced normal): the forward solve starts at its first nonzero.
  double project(const Eigen::VectorXd& n, double& dnorm2, bool steps = true,
                 const int* idx = nullptr, int nnz = 0);
  const Eigen::VectorXd& z() const { return z_; }
  const Eigen::VectorXd& r() const { return r_; }

  // Append the normal last passed to project() (requires |d2| > 0).
  void add();
  // Remove active column k (0 <= k < active()).
  void drop(int k);

  // y = -Hr^-1 gr (minimiser without active constraints).
  void unconstrainedMinimiser(const Eigen::VectorXd& gr, Eigen::VectorXd& y);
  // For slacks s of the active rows at y (n_i^T y - b_i), computes the step dy that makes all
  // active rows tight while staying a minimiser on their manifold, and the multipliers u.
  void equalityStep(const Eigen::VectorXd& s, Eigen::VectorXd& dy, Eigen::VectorXd& u);

 private:
  void solveR(Eigen::VectorXd& x, int q) const;                       // x(0:q) = R^-1 x(0:q)
  void applyJ(const Eigen::VectorXd& x, Eigen::VectorXd& out) const;  // out = J x = L^-T x

  int m_ = 0, q_ = 0;
  Eigen::MatrixXd l_, j_, jt_, q1_, r_mat_;  // L, J0 = L^-T, J0^T, Q1, R
  Eigen::VectorXd b_, d1_, c_, z_, r_, w_;
};

}  // namespace passid::qp
