// Data of one dense convex QP, the solver settings and the solution record.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "passid/qp/status.hpp"

namespace passid::qp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// min 1/2 x^T H x + g^T x  s.t.  A x = b,  l <= C x <= u,  x_lo <= x <= x_hi.
// H: symmetric; only its lower triangle is read. A, C may have zero rows. l, u may hold
// -inf / +inf (one-sided rows); x_lo, x_hi are either both empty (no bounds) or of size n.
struct Problem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::MatrixXd C;
  Eigen::VectorXd l, u;
  Eigen::VectorXd x_lo, x_hi;

  int n() const { return static_cast<int>(H.rows()); }
  int nEq() const { return static_cast<int>(A.rows()); }
  int nIneq() const { return static_cast<int>(C.rows()); }
  bool hasBounds() const { return x_lo.size() > 0 || x_hi.size() > 0; }
};

struct Settings {
  int max_iterations = 0;     // active-set changes; 0 = automatic (5 * (n + rows + bounds) + 50)
  double time_limit_s = 0.0;  // wall-clock budget per solve; 0 = none
  double feasibility_tol = 1e-10;  // allowed violation of a row, relative to its norm and bound
  double dependency_tol = 1e-10;   // a new normal is "dependent" if |its free part| <= tol * |it|
  double rank_tol = 1e-11;         // equality pivots below rank_tol * max|A| count as redundant
  double regularisation = 0.0;     // delta added to diag(H) (solves the regularised QP)
  bool warm_start = false;         // start from the solver's stored active set (see Solver)
};

// Sign convention of the multipliers (all in original ordering):
//   H x + g + A^T y_eq + C^T z_ineq + z_bound = 0,
//   z_ineq(i) > 0 only if row i sits at its upper bound u_i, < 0 only if at its lower bound l_i
//   (same for z_bound with x_hi / x_lo). active_ineq / active_bound hold +1 (upper), -1 (lower),
//   0 (inactive).
struct Result {
  Status status = Status::BadInput;
  Eigen::VectorXd x;
  double objective = 0.0;
  Eigen::VectorXd y_eq;
  Eigen::VectorXd z_ineq;
  Eigen::VectorXd z_bound;
  Eigen::VectorXi active_ineq;
  Eigen::VectorXi active_bound;
  int iterations = 0;       // dual iterations: active-set additions + deletions after seeding
  int warm_start_size = 0;  // constraints kept from the warm-start seed (0 for a cold solve)
  int equality_rank = 0;    // rank of A found by the elimination (< rows: redundant equalities)
};

}  // namespace passid::qp
