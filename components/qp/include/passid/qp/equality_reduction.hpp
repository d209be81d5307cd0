// Elimination of A x = b by variable reduction: x_B = d - T x_N after an LU of A.
#pragma once

#include <Eigen/Core>

namespace passid::qp {

// Factor P_r A P_c = L [U11 U12] by Gaussian elimination of the rows in order, each pivoting on
// its largest remaining coefficient (rank k detected on the way; redundant rows go last). In the
// permuted variables xp = P_c^T x = [x_B; x_N] the equalities read x_B = d - T x_N with
// T = U11^{-1} U12, so every feasible point is x = P_c [d - T y; y] for a free y of size n - k
// (the null-space basis Z = P_c [-T; I]). resize() sizes every buffer for the largest n and p;
// factor() then accepts any A up to that size. Nothing allocates after resize().
class EqualityReduction {
 public:
  void resize(int n_max, int p_max);

  // Returns false if the equalities are inconsistent (redundant rows with a non-zero residual).
  bool factor(const Eigen::Ref<const Eigen::MatrixXd>& A,
              const Eigen::Ref<const Eigen::VectorXd>& b, double rank_tol);

  int n() const { return n_; }
  int rank() const { return k_; }
  int freeDim() const { return n_ - k_; }

  // Hp = P_c^T (H + delta I) P_c, Hr = Z^T Hp Z, gr = Z^T (gp + Hp xp0), xp0 = [d; 0]. Only the
  // lower triangle of H is read (H symmetric), only the lower triangle of Hr is written.
  void reduce(const Eigen::Ref<const Eigen::MatrixXd>& H,
              const Eigen::Ref<const Eigen::VectorXd>& g, double delta);
  // Reduced Hessian buffer (lower triangle of its top-left freeDim() square) and gradient.
  const Eigen::MatrixXd& reducedHessian() const { return hr_; }
  const Eigen::VectorXd& reducedGradient() const { return gr_; }

  // x (original order) = P_c [d - T y; y].
  void expand(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> x);
  // Reduced normal Z^T c of an original-order vector c.
  void reduceNormal(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out);
  // Reduced normal Z^T c of a sparse c (nnz entries vals at original columns cols).
  void reduceSparse(const int* cols, const double* vals, int nnz, Eigen::Ref<Eigen::VectorXd> out);
  // Reduced normal Z^T e_j of the unit vector of original variable j.
  void reduceUnit(int j, Eigen::Ref<Eigen::VectorXd> out) const;
  // Position of original variable j among the free variables y, or -1 if it is a pivot.
  int freeIndex(int j) const {
    const int s = position_[j];
    return s >= k_ ? s - k_ : -1;
  }
  // Equality multipliers y with A^T y = -v (v original order; redundant rows get 0).
  void multipliers(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> y);

 private:
  bool eliminate(const Eigen::Ref<const Eigen::VectorXd>& b, double rank_tol);

  int n_ = 0, p_ = 0, k_ = 0, n_max_ = 0, p_max_ = 0;
  Eigen::MatrixXd at_;         // n x p, holds (P_r A P_c)^T overwritten by U^T (lower) and L^T
  Eigen::VectorXd c_;          // transformed right-hand side
  Eigen::VectorXd row_scale_;  // largest coefficient of each equality row
  Eigen::VectorXi rowperm_;    // rowperm_[j] = original equality row at permuted row j
  Eigen::VectorXi colperm_;    // colperm_[s] = original variable at permuted position s
  Eigen::VectorXi position_;   // position_[j] = permuted position of original variable j
  int identity_from_ = 0;      // colperm_[s] == s for every s >= identity_from_
  Eigen::MatrixXd tt_;         // (n - k) x k: T^T, rows of T contiguous
  Eigen::VectorXd d_;          // k
  Eigen::MatrixXd hp_;         // n x n
  Eigen::MatrixXd hz_;         // n x (n - k): Hp Z
  Eigen::MatrixXd hr_;         // (n - k) x (n - k)
  Eigen::VectorXd gr_, work_n_, work_k_;
};

}  // namespace passid::qp
