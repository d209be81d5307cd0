// Degenerate feasible QPs with a known optimum: more rows tight at the optimum than free variables,
// rows implied by other tight rows or by an equality, ill-conditioned Hessians. The solver must
// return Optimal at that optimum, cold and warm-started from the optimum's own active set.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <random>

#include "passid/qp/solver.hpp"
#include "qp_test_utils.hpp"

namespace passid::qp {
namespace {

/// A strictly convex QP whose optimum x* is built in: `tight` independent rows tight at x*
/// (multipliers of random sign convention and size, some zero), `implied` rows that are
/// positive combinations of two tight rows of the same side (tight too, multiplier 0),
/// `eq_multiples` rows that are multiples of an equality row (tight), and inactive rows.
struct Degenerate {
  Problem p;
  Eigen::VectorXd x_star;
  Eigen::VectorXi active_ineq, active_bound;  // every row tight at x* (the optimum's own set)
};

Degenerate degenerateProblem(std::mt19937& rng, int n, int n_eq, int tight, int implied,
                             int eq_multiples, int inactive, double cond_log10,
                             double row_cond_log10) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto randn = [&](int r, int c) { return test::gaussianMatrix(rng, r, c); };
  Degenerate d;
  Problem& p = d.p;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(randn(n, n));
  const Eigen::MatrixXd q = qr.householderQ();
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) eig[i] = std::pow(10.0, cond_log10 * unit(rng));
  eig[0] = 1.0;
  eig[n - 1] = std::pow(10.0, cond_log10);
  p.H = q * eig.asDiagonal() * q.transpose();
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
  d.x_star = randn(n, 1);
  const Eigen::VectorXd& xs = d.x_star;
  p.A = randn(n_eq, n);
  p.b = p.A * xs;
  const int m = tight + implied + eq_multiples + inactive;
  p.C.resize(m, n);
  p.l.resize(m);
  p.u.resize(m);
  d.active_ineq.setZero(m);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(m);
  int row = 0;
  // the tight rows' normals: unit rows of a matrix whose singular values span row_cond_log10
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(randn(tight, n), Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::VectorXd sv(std::min(tight, n));
  for (int i = 0; i < sv.size(); ++i)
    sv[i] = std::pow(10.0, -row_cond_log10 * i / std::max<int>(1, static_cast<int>(sv.size()) - 1));
  const Eigen::MatrixXd ill = svd.matrixU() * sv.asDiagonal() * svd.matrixV().transpose();
  for (int i = 0; i < tight; ++i, ++row) {
    p.C.row(row) = ill.row(i) / ill.row(i).norm();
    const double value = p.C.row(row).dot(xs);
    const int side = unit(rng) < 0.5 ? -1 : 1;
    p.l[row] = side < 0 ? value : -kInf;
    p.u[row] = side > 0 ? value : kInf;
    d.active_ineq[row] = side;
    // a quarter of the tight rows carry no multiplier (weakly active: dual degenerate)
    z[row] = unit(rng) < 0.25 ? 0.0 : side * std::pow(10.0, 2.0 * unit(rng) - 1.0);
  }
  std::uniform_int_distribution<int> pick(0, std::max(tight - 1, 0));
  for (int i = 0; i < implied; ++i, ++row) {
    int a = pick(rng), b = pick(rng);
    for (int tries = 0; tries < 20 && (a == b || d.active_ineq[a] != d.active_ineq[b]); ++tries)
      b = pick(rng);
    const int side = d.active_ineq[a];
    const double wa = 0.5 + unit(rng), wb = d.active_ineq[b] == side && a != b ? unit(rng) : 0.0;
    p.C.row(row) = wa * p.C.row(a) + wb * p.C.row(b);
    const double value = p.C.row(row).dot(xs);
    p.l[row] = side < 0 ? value : -kInf;
    p.u[row] = side > 0 ? value : kInf;
    d.active_ineq[row] = side;
  }
  std::uniform_int_distribution<int> pick_eq(0, std::max(n_eq - 1, 0));
  for (int i = 0; i < eq_multiples; ++i, ++row) {
    const int e = pick_eq(rng);
    p.C.row(row) = (1.0 + 2.0 * unit(rng)) * p.A.row(e);
    const double value = p.C.row(row).dot(xs);
    const int side = unit(rng) < 0.5 ? -1 : 1;
    p.l[row] = side < 0 ? value : -kInf;
    p.u[row] = side > 0 ? value : kInf;
    d.active_ineq[row] = side;
  }
  for (int i = 0; i < inactive; ++i, ++row) {
    p.C.row(row) = randn(1, n);
    const double value = p.C.row(row).dot(xs);
    p.l[row] = value - 0.5 - unit(rng);
    p.u[row] = value + 0.5 + unit(rng);
  }
  p.x_lo = xs.array() - 5.0;
  p.x_hi = xs.array() + 5.0;
  d.active_bound.setZero(n);
  const Eigen::VectorXd y = randn(n_eq, 1);
  // stationarity at x*: H x* + g + A^T y + C^T z = 0 (z < 0 at a lower bound)
  p.g = -(p.H * xs + p.A.transpose() * y + p.C.transpose() * z);
  return d;
}

struct Outcome {
  int solved = 0, infeasible = 0, other = 0, wrong = 0;
};

void record(Outcome& o, Status status, const Eigen::VectorXd& x, const Eigen::VectorXd& x_star) {
  if (status == Status::Infeasible) {
    ++o.infeasible;
    return;
  }
  if (status != Status::Optimal) {
    ++o.other;
    return;
  }
  ++o.solved;
  if ((x - x_star).norm() > 1e-5 * (1.0 + x_star.norm())) ++o.wrong;
}

void expectAllSolved(const Outcome& o, int problems, const char* what) {
  std::printf("%s: %d optimal (%d away from x*), %d infeasible, %d other of %d\n", what, o.solved,
              o.wrong, o.infeasible, o.other, problems);
  EXPECT_EQ(o.solved, problems) << what;
  EXPECT_EQ(o.infeasible, 0) << what << ": a feasible problem reported Infeasible";
  EXPECT_EQ(o.wrong, 0) << what << ": an Optimal that is not the optimum";
}

/// Solves `problems` problems of `make` cold and warm-started from their optimum's active set;
/// every one must be Optimal at its x*.
template <typename Make>
void solveColdAndWarm(int problems, Make make) {
  Outcome cold, warm;
  for (int k = 0; k < problems; ++k) {
    const Degenerate d = make();
    Solver s;
    Settings settings;
    record(cold, s.solve(d.p, settings), s.result().x, d.x_star);
    Solver w;
    w.resize(d.p.n(), d.p.nEq(), d.p.nIneq(), true);
    ASSERT_TRUE(w.warmStart(d.active_ineq, d.active_bound));
    settings.warm_start = true;
    record(warm, w.solve(d.p, settings), w.result().x, d.x_star);
  }
  expectAllSolved(cold, problems, "cold");
  expectAllSolved(warm, problems, "warm from the optimum's active set");
}

// More rows tight at the optimum than free variables (20 variables, 4 equalities: 16 free; 18
// tight rows whose normals have a condition number of 1e7, 6 implied ones), Hessian condition
// number 1e7: cold and warm.
TEST(QpDegenerate, OverdeterminedVerticesSolveColdAndWarm) {
  std::mt19937 rng(7);
  solveColdAndWarm(200, [&] { return degenerateProblem(rng, 20, 4, 18, 6, 0, 10, 7.0, 7.0); });
}

// Fewer tight rows than free variables, implied rows among them (a row that depends on rows
// already active), and rows that are multiples of an equality row in the seed. Before the seeds
// were tested against the row's own norm, the warm solves gave 86 Infeasible and 52 Optimal
// away from x* in these 200.
TEST(QpDegenerate, RowsImpliedByActiveRowsOrByEqualitiesSolveColdAndWarm) {
  std::mt19937 rng(11);
  solveColdAndWarm(200, [&] { return degenerateProblem(rng, 20, 4, 14, 6, 3, 10, 7.0, 6.0); });
}

// An equality written as two rows, c x >= l and -c x >= -l (1 - eps): once the first is active the
// second is a multiple of it, violated by l eps, and the GI step finds it dependent with nothing
// to drop. For l eps within the rows' rounding (eps 1e-9 against feasibility_tol 1e-10) that was
// a false Infeasible. It is held to kImpliedTol x feasibility_tol (components/qp/README.md):
// eps = 1e-9 solves Optimal, eps = 1e-4 stays a certified Infeasible.
TEST(QpDegenerate, ARowImpliedByAnActiveRowWithinItsRoundingHolds) {
  for (const double eps : {1e-9, 1e-4}) {
    Problem p;
    const int n = 3;
    p.H = Eigen::MatrixXd::Identity(n, n);
    p.g = Eigen::VectorXd::Constant(n, 1.0);  // unconstrained minimiser at -1: both rows bind
    p.A.resize(0, n);
    p.b.resize(0);
    p.C.resize(2, n);
    p.C.row(0) << 1.0, 2.0, -1.0;
    p.C.row(1) = -p.C.row(0);
    const double l = 4.0;
    p.l.resize(2);
    p.u.resize(2);
    p.l << l, -l * (1.0 - eps);  // c x >= l and -c x >= -l (1 - eps): c x <= l - l eps
    p.u << kInf, kInf;
    Solver s;
    const Status status = s.solve(p);
    if (eps < 1e-6) {
      ASSERT_EQ(status, Status::Optimal) << "eps " << eps;
      const double cx = p.C.row(0).dot(s.result().x);
      EXPECT_NEAR(cx, l, 1e-6) << "eps " << eps;
      EXPECT_LE(cx - l * (1.0 - eps), 1e3 * 1e-10 * (p.C.row(0).norm() + l)) << "eps " << eps;
    } else {
      EXPECT_EQ(status, Status::Infeasible) << "eps " << eps;
    }
  }
}

}  // namespace
}  // namespace passid::qp
