// Dense convex QP solver: equality elimination + Goldfarb-Idnani dual active set, warm-startable.
#pragma once

#include <Eigen/Core>

#include "passid/qp/active_set_factor.hpp"
#include "passid/qp/equality_reduction.hpp"
#include "passid/qp/problem.hpp"
#include "passid/qp/row_store.hpp"

namespace passid::qp {

class Solver {
 public:
  Solver() = default;
  Solver(int n, int n_eq, int n_ineq, bool bounds = true) { resize(n, n_eq, n_ineq, bounds); }

  // Size every buffer (allocates). solve() calls it itself when the dimensions change.
  void resize(int n, int n_eq, int n_ineq, bool bounds = true);

  // Solve; with settings.warm_start the stored active set (the previous solve's, or the one
  // given to warmStart()) seeds the active set. No heap allocation when sizes are unchanged.
  Status solve(const Problem& problem, const Settings& settings = Settings{});
  const Result& result() const { return result_; }

  // Seed for the next warm-started solve: +1 upper, -1 lower, 0 inactive per row / bound.
  // Returns false (and keeps the old seed) if the sizes do not match the workspace.
  bool warmStart(const Eigen::VectorXi& active_ineq, const Eigen::VectorXi& active_bound);

 private:
  bool sizesMatch(const Problem& p) const;
  // Constraint ids: 0..n_ineq-1 rows of C, n_ineq + j the bound of variable j; side -1 lower,
  // +1 upper. The one-sided form is n^T y >= b in the reduced variables y.
  // Also records in np_idx_ / np_nnz_ the nonzero positions of a sparse reduced normal (a row
  // or bound that touches no pivot variable), -1 otherwise.
  void normal(int id, int side, Eigen::VectorXd& out);
  double project(double& dnorm2, bool steps = true);  // f_.project(np_) using its sparsity
  double slack(int id, int side, const Problem& p) const;
  void updatePrimal();
  enum class Scan {
    All,
    Sparse,
    Dense
  };  // which constraints: all; sparse rows + bounds; dense rows
  int mostViolated(const Problem& p, int& side, double tol, Scan scan = Scan::All) const;
  void seedWarmStart(const Problem& p, const Settings& s);
  void dropActive(int k);
  // True when `reduced`, the reduced normal of constraint `id`, is negligible against the row's
  // own norm (dependency_tol): the row is a combination of the equalities, constant where they
  // hold.
  bool impliedByEqualities(int id, const Eigen::Ref<const Eigen::VectorXd>& reduced,
                           double dep2) const;
  // Whether a violation of `id` is within the rounding of the rows that imply it (kImpliedTol x
  // feasibility_tol, relative to the row's norm and bound): such a row is set aside (aside_).
  bool withinRounding(int id, double violation, const Problem& p, const Settings& s) const;
  // At the end: rows set aside that the iterate now violates beyond their rounding are put
  // back (true if any), to be added or found infeasible like any other row.
  bool releaseViolatedAside(const Problem& p, const Settings& s);
  // primal = false: no iterate exists (bad data, inconsistent equalities, not convex).
  Status finish(const Problem& p, const Settings& s, Status status, int iterations,
                bool primal = true);

  int n_ = -1, p_ = -1, mi_ = -1, nb_ = -1;
  EqualityReduction eq_;
  RowStore rows_;
  ActiveSetFactor f_;
  Result result_;
  Eigen::VectorXi warm_ineq_, warm_bound_;

  Eigen::VectorXd y_, x_, cx_, np_, s_act_, dy_, u_, v_, hx_;
  Eigen::VectorXi state_;  // per constraint: side when active, 0 otherwise
  Eigen::VectorXi aside_;  // per constraint: 1 when set aside as implied (withinRounding)
  Eigen::VectorXi act_id_, act_side_;
  Eigen::VectorXi bounded_;  // variables with a finite bound (bounded_count_ of them)
  int bounded_count_ = 0;
  Eigen::VectorXi np_idx_;  // nonzero positions of np_ when it is sparse (np_nnz_ >= 0)
  int np_nnz_ = -1;
};

}  // namespace passid::qp
