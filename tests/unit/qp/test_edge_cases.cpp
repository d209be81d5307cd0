// Bad input, infeasibility, non-convexity, degeneracy, redundancy and limits of passid_qp.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "passid/qp/solver.hpp"
#include "qp_test_utils.hpp"

namespace passid::qp {
namespace {

Problem smallProblem() {
  std::mt19937 rng(11);
  test::RandomSpec spec;
  spec.n = 8;
  spec.n_eq = 2;
  spec.n_ineq = 10;
  return test::randomProblem(rng, spec);
}

TEST(QpStatus, NamesAreDistinct) {
  std::set<std::string> names;
  for (Status s : {Status::Optimal, Status::Infeasible, Status::IterationLimit, Status::TimeLimit,
                   Status::NotConvex, Status::BadInput})
    names.insert(to_string(s));
  EXPECT_EQ(names.size(), 6u);
  EXPECT_STREQ(to_string(Status::Optimal), "optimal");
}

TEST(QpBadInput, NanInfAndSizesAreReported) {
  const Problem good = smallProblem();
  Solver solver;
  ASSERT_EQ(solver.solve(good), Status::Optimal);
  auto expectBad = [&](Problem p, const char* what) {
    EXPECT_EQ(solver.solve(p), Status::BadInput) << what;
    EXPECT_EQ(solver.result().status, Status::BadInput) << what;
  };
  Problem p = good;
  p.H(1, 2) = std::nan("");
  expectBad(p, "NaN in H");
  p = good;
  p.g[0] = kInf;
  expectBad(p, "Inf in g");
  p = good;
  p.A(0, 0) = -kInf;
  expectBad(p, "Inf in A");
  p = good;
  p.b[1] = std::nan("");
  expectBad(p, "NaN in b");
  p = good;
  p.C(3, 3) = std::nan("");
  expectBad(p, "NaN in C");
  p = good;
  p.l[0] = std::nan("");
  expectBad(p, "NaN in l");
  p = good;
  p.l[0] = kInf;
  expectBad(p, "l = +inf");
  p = good;
  p.x_hi[0] = -kInf;
  expectBad(p, "x_hi = -inf");
  p = good;
  p.g.resize(7);
  expectBad(p, "g size");
  p = good;
  p.H.conservativeResize(8, 7);
  expectBad(p, "H not square");
  p = good;
  p.C.conservativeResize(10, 9);
  expectBad(p, "C columns");
  p = good;
  p.u.resize(9);
  expectBad(p, "u size");
  p = good;
  p.b.resize(3);
  expectBad(p, "b size");
  p = good;
  p.x_lo.resize(0);
  expectBad(p, "only x_hi given");
  p = good;
  p.H.resize(0, 0);
  p.g.resize(0);
  expectBad(p, "empty problem");
  // The solver still works afterwards.
  EXPECT_EQ(solver.solve(good), Status::Optimal);
}

TEST(QpInfeasible, CrossedBoundsAndInconsistentEqualities) {
  Solver solver;
  Problem p = smallProblem();
  p.l[2] = p.u[2] + 1.0;
  if (p.u[2] == kInf) p.l[2] = 1e300, p.u[2] = 0.0;
  EXPECT_EQ(solver.solve(p), Status::Infeasible);
  p = smallProblem();
  p.x_lo[1] = p.x_hi[1] + 0.5;
  EXPECT_EQ(solver.solve(p), Status::Infeasible);
  p = smallProblem();
  p.A.conservativeResize(3, Eigen::NoChange);
  p.b.conservativeResize(3);
  p.A.row(2) = p.A.row(0) + p.A.row(1);
  p.b[2] = p.b[0] + p.b[1] + 1.0;  // contradicts the first two rows
  EXPECT_EQ(solver.solve(p), Status::Infeasible);
}

TEST(QpInfeasible, ConflictingRowsAreDetected) {
  std::mt19937 rng(5);
  Solver solver;
  int detected = 0;
  for (int t = 0; t < 50; ++t) {
    test::RandomSpec spec;
    spec.n = 6 + t % 20;
    spec.n_eq = t % 3;
    spec.n_ineq = 2 * spec.n;
    Problem p = test::randomProblem(rng, spec);
    // c^T x >= 1 and (-c)^T x >= 1 can never hold together; hide them among the rows.
    const Eigen::VectorXd c = p.C.row(0).transpose();
    p.l[0] = 1.0, p.u[0] = kInf;
    p.C.row(spec.n_ineq - 1) = -2.0 * c.transpose();
    p.l[spec.n_ineq - 1] = 2.0, p.u[spec.n_ineq - 1] = kInf;
    detected += solver.solve(p) == Status::Infeasible;
  }
  EXPECT_EQ(detected, 50);
}

TEST(QpInfeasible, EqualitiesAgainstBounds) {
  Problem p;
  p.H = Eigen::MatrixXd::Identity(3, 3);
  p.g = Eigen::VectorXd::Zero(3);
  p.A = Eigen::MatrixXd::Ones(1, 3);
  p.b = Eigen::VectorXd::Constant(1, 10.0);  // sum = 10 but every x_i <= 1
  p.C.resize(0, 3);
  p.x_lo = Eigen::VectorXd::Zero(3);
  p.x_hi = Eigen::VectorXd::Ones(3);
  Solver solver;
  EXPECT_EQ(solver.solve(p), Status::Infeasible);
  p.b[0] = 2.5;
  ASSERT_EQ(solver.solve(p), Status::Optimal);
  EXPECT_NEAR(solver.result().x.sum(), 2.5, 1e-12);
  EXPECT_LE(test::kktResidual(p, solver.result()).worst(), 1e-12);
}

TEST(QpNotConvex, IndefiniteAndSemidefinite) {
  Problem p = smallProblem();
  p.H(0, 0) = -50.0;
  Solver solver;
  EXPECT_EQ(solver.solve(p), Status::NotConvex);
  // Semidefinite with a zero direction that the equalities do not remove.
  Problem q;
  q.H = Eigen::MatrixXd::Zero(3, 3);
  q.H(0, 0) = 1.0;
  q.H(1, 1) = 1.0;
  q.g = Eigen::Vector3d(1.0, 2.0, 3.0);
  q.A.resize(0, 3);
  q.C = Eigen::MatrixXd::Identity(3, 3);
  q.l = Eigen::VectorXd::Constant(3, -1.0);
  q.u = Eigen::VectorXd::Constant(3, 1.0);
  EXPECT_EQ(solver.solve(q), Status::NotConvex);
  // The documented regularisation makes it solvable: min over x3 in [-1, 1] of 3 x3 -> -1.
  Settings s;
  s.regularisation = 1e-8;
  ASSERT_EQ(solver.solve(q, s), Status::Optimal);
  // The step from the unconstrained minimiser (x3 = -3e8) costs accuracy: 1e-6, not 1e-9.
  EXPECT_NEAR(solver.result().x[2], -1.0, 1e-6);
  EXPECT_NEAR(solver.result().x[0], -1.0, 1e-6);
  // Only the reduced Hessian must be positive definite: x3 is fixed by an equality.
  q.A = Eigen::RowVector3d(0.0, 0.0, 1.0);
  q.b = Eigen::VectorXd::Constant(1, 0.5);
  ASSERT_EQ(solver.solve(q), Status::Optimal);
  EXPECT_NEAR(solver.result().x[2], 0.5, 1e-12);
  EXPECT_LE(test::kktResidual(q, solver.result()).worst(), 1e-12);
}

TEST(QpDegenerate, ManyConstraintsThroughTheOptimum) {
  // At x* more constraints are tight than there are variables (a degenerate vertex), and the
  // unconstrained minimiser lies outside: the solver must handle the dependent normals.
  std::mt19937 rng(21);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Solver solver;
  for (int t = 0; t < 100; ++t) {
    const int n = 5 + t % 25, rows = n + 10;
    Problem p;
    p.H = Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd xs(n);
    for (int i = 0; i < n; ++i) xs[i] = gauss(rng);
    p.C.resize(rows, n);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < n; ++j) p.C(i, j) = gauss(rng);
    // Some rows duplicated or scaled copies of others: linearly dependent active normals.
    for (int i = 0; i < 5; ++i) p.C.row(n + i) = (1.0 + i) * p.C.row(i);
    p.l = p.C * xs;
    p.u = Eigen::VectorXd::Constant(rows, kInf);
    // g = -(H x* - C^T mu) with mu >= 0 on the first rows: x* is optimal, all rows tight.
    Eigen::VectorXd mu = Eigen::VectorXd::Zero(rows);
    for (int i = 0; i < std::min(n, rows); ++i) mu[i] = 0.5 + std::abs(gauss(rng));
    p.g = -(p.H * xs - p.C.transpose() * mu);
    p.A.resize(0, n);
    ASSERT_EQ(solver.solve(p), Status::Optimal) << "trial " << t;
    EXPECT_LE((solver.result().x - xs).cwiseAbs().maxCoeff(), 1e-8) << "trial " << t;
    EXPECT_LE(test::kktResidual(p, solver.result()).worst(), 1e-9) << "trial " << t;
  }
}

TEST(QpRedundant, DependentEqualitiesAreDropped) {
  std::mt19937 rng(31);
  Solver solver;
  for (int t = 0; t < 100; ++t) {
    test::RandomSpec spec;
    spec.n = 10 + t % 30;
    spec.n_eq = 2 + t % 5;
    spec.n_ineq = spec.n;
    spec.redundant_eq = true;
    Problem p = test::randomProblem(rng, spec);
    // And an exact duplicate row.
    p.A.conservativeResize(p.A.rows() + 1, Eigen::NoChange);
    p.b.conservativeResize(p.b.size() + 1);
    p.A.row(p.A.rows() - 1) = p.A.row(1);
    p.b[p.b.size() - 1] = p.b[1];
    ASSERT_EQ(solver.solve(p), Status::Optimal);
    EXPECT_EQ(solver.result().equality_rank, spec.n_eq);
    EXPECT_LE(test::kktResidual(p, solver.result()).worst(), 1e-9);
  }
}

TEST(QpSpecialCases, UnconstrainedEqualityOnlyAndTwoSidedEqualRows) {
  std::mt19937 rng(41);
  Solver solver;
  test::RandomSpec spec;
  spec.n = 12;
  spec.n_eq = 0;
  spec.n_ineq = 0;
  spec.bounds = false;
  Problem p = test::randomProblem(rng, spec);
  ASSERT_EQ(solver.solve(p), Status::Optimal);
  const Eigen::VectorXd x_unc = -p.H.ldlt().solve(p.g);
  EXPECT_LE((solver.result().x - x_unc).norm(), 1e-9 * (1.0 + x_unc.norm()));
  // Equality only: compare with the KKT system.
  spec.n_eq = 4;
  p = test::randomProblem(rng, spec);
  ASSERT_EQ(solver.solve(p), Status::Optimal);
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(16, 16);
  kkt.topLeftCorner(12, 12) = p.H;
  kkt.topRightCorner(12, 4) = p.A.transpose();
  kkt.bottomLeftCorner(4, 12) = p.A;
  Eigen::VectorXd rhs(16);
  rhs << -p.g, p.b;
  const Eigen::VectorXd sol = kkt.fullPivLu().solve(rhs);
  EXPECT_LE((solver.result().x - sol.head(12)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((solver.result().y_eq - sol.tail(4)).cwiseAbs().maxCoeff(), 1e-7);
  // Rows of C with l == u act as equalities.
  Problem q = p;
  q.C = p.A;
  q.l = p.b;
  q.u = p.b;
  q.A.resize(0, 12);
  q.b.resize(0);
  ASSERT_EQ(solver.solve(q), Status::Optimal);
  EXPECT_LE((solver.result().x - sol.head(12)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((solver.result().z_ineq - sol.tail(4)).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(QpLimits, IterationAndTimeLimits) {
  std::mt19937 rng(51);
  test::RandomSpec spec;
  spec.n = 60;
  spec.n_eq = 10;
  spec.n_ineq = 120;
  const Problem p = test::randomProblem(rng, spec);
  Solver solver;
  ASSERT_EQ(solver.solve(p), Status::Optimal);
  const int needed = solver.result().iterations;
  ASSERT_GT(needed, 3);
  Settings s;
  s.max_iterations = needed - 1;
  EXPECT_EQ(solver.solve(p, s), Status::IterationLimit);
  EXPECT_EQ(solver.result().iterations, needed - 1);
  s.max_iterations = needed;
  EXPECT_EQ(solver.solve(p, s), Status::Optimal);
  s = Settings{};
  s.time_limit_s = 1e-9;
  EXPECT_EQ(solver.solve(p, s), Status::TimeLimit);
  s.time_limit_s = 10.0;
  EXPECT_EQ(solver.solve(p, s), Status::Optimal);
}

TEST(QpResize, ChangingDimensionsBetweenSolves) {
  std::mt19937 rng(61);
  Solver solver(30, 5, 40);
  for (int t = 0; t < 20; ++t) {
    test::RandomSpec spec;
    spec.n = 5 + (t * 7) % 40;
    spec.n_eq = t % 4;
    spec.n_ineq = (t * 5) % 50;
    spec.bounds = t % 2 == 0;
    const Problem p = test::randomProblem(rng, spec);
    ASSERT_EQ(solver.solve(p), Status::Optimal);
    EXPECT_EQ(solver.result().x.size(), spec.n);
    EXPECT_LE(test::kktResidual(p, solver.result()).worst(), 1e-9);
  }
}

TEST(QpSparseRows, PatternChangesBetweenSolvesAreSeen) {
  // Sparse rows keep their pattern between solves when it is unchanged; here the counts stay
  // the same but the positions move, and a fresh solver must give the same answers.
  std::mt19937 rng(71);
  test::RandomSpec spec;
  spec.n = 30;
  spec.n_eq = 4;
  spec.n_ineq = 60;
  spec.sparse_rows = 1.0;
  Solver reused;
  Settings warm;
  warm.warm_start = true;
  Problem base;
  for (int t = 0; t < 30; ++t) {
    if (t % 2 == 0) base = test::randomProblem(rng, spec);
    Problem p = base;
    if (t % 2 == 1) {  // rename the variables cyclically: same counts, moved positions
      Eigen::PermutationMatrix<Eigen::Dynamic> perm(spec.n);
      for (int j = 0; j < spec.n; ++j) perm.indices()[j] = (j + 1) % spec.n;
      p.H = perm.transpose() * p.H * perm;
      p.g = perm.transpose() * p.g;
      p.A = p.A * perm;
      p.C = p.C * perm;
      p.x_lo = perm.transpose() * p.x_lo;
      p.x_hi = perm.transpose() * p.x_hi;
    }
    Solver fresh;
    ASSERT_EQ(fresh.solve(p), Status::Optimal);
    ASSERT_EQ(reused.solve(p, t % 4 == 1 ? warm : Settings{}), Status::Optimal);
    EXPECT_LE((reused.result().x - fresh.result().x).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE(test::kktResidual(p, reused.result()).worst(), 1e-9);
  }
}

TEST(QpHessian, OnlyTheLowerTriangleIsRead) {
  std::mt19937 rng(77);
  Solver solver;
  for (int t = 0; t < 20; ++t) {
    test::RandomSpec spec;
    spec.n = 10 + t;
    spec.n_eq = t % 4;
    spec.n_ineq = 2 * spec.n;
    const Problem p = test::randomProblem(rng, spec);
    ASSERT_EQ(solver.solve(p), Status::Optimal);
    const Eigen::VectorXd x = solver.result().x;
    const double f = solver.result().objective;
    Problem q = p;
    q.H.triangularView<Eigen::StrictlyUpper>().setConstant(1e6);  // garbage above the diagonal
    ASSERT_EQ(solver.solve(q), Status::Optimal);
    EXPECT_LE((solver.result().x - x).cwiseAbs().maxCoeff(),
              1e-9 * (1.0 + x.cwiseAbs().maxCoeff()));
    EXPECT_NEAR(solver.result().objective, f, 1e-9 * (1.0 + std::abs(f)));
  }
}

TEST(QpKktCheck, DetectsAWrongSolution) {
  // The residual used everywhere above is not vacuous: a slightly wrong answer fails it.
  const Problem p = smallProblem();
  Solver solver;
  ASSERT_EQ(solver.solve(p), Status::Optimal);
  Result r = solver.result();
  EXPECT_LE(test::kktResidual(p, r).worst(), 1e-9);
  r.x[0] += 1e-6;
  EXPECT_GT(test::kktResidual(p, r).worst(), 1e-9);
  r = solver.result();
  r.z_ineq *= 1.0 + 1e-6;
  r.z_bound *= 1.0 + 1e-6;
  EXPECT_GT(test::kktResidual(p, r).worst(), 1e-9);
}

}  // namespace
}  // namespace passid::qp
