// Random feasible strictly convex QPs (sizes 5..150): scaled KKT residuals must be <= 1e-9.
#include <gtest/gtest.h>

#include "passid/qp/solver.hpp"
#include "qp_test_utils.hpp"

namespace passid::qp {
namespace {

struct Tally {
  int solved = 0, active_total = 0;
  double worst = 0.0;
};

void runBatch(std::mt19937& rng, int count, int n_min, int n_max, Tally& tally) {
  std::uniform_int_distribution<int> size(n_min, n_max);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Solver solver;
  for (int t = 0; t < count; ++t) {
    test::RandomSpec spec;
    spec.n = size(rng);
    spec.n_eq = static_cast<int>(unit(rng) * spec.n / 3);
    spec.n_ineq = static_cast<int>(unit(rng) * 2 * spec.n);
    spec.bounds = unit(rng) < 0.5;
    spec.cond_log10 = 4.0 * unit(rng);
    spec.redundant_eq = unit(rng) < 0.2;
    spec.equal_rows = unit(rng) < 0.1 ? 0.1 : 0.0;
    spec.sparse_rows = unit(rng) < 0.5 ? 0.6 : 0.0;
    const Problem p = test::randomProblem(rng, spec);
    ASSERT_EQ(solver.solve(p), Status::Optimal)
        << "n=" << spec.n << " eq=" << spec.n_eq << " ineq=" << spec.n_ineq << " trial " << t;
    const test::Kkt k = test::kktResidual(p, solver.result());
    EXPECT_LE(k.worst(), 1e-9) << "n=" << spec.n << " st=" << k.stationarity << " pr=" << k.primal
                               << " du=" << k.dual << " co=" << k.complementarity;
    tally.worst = std::max(tally.worst, k.worst());
    tally.active_total += (solver.result().active_ineq.array() != 0).count() +
                          (solver.result().active_bound.array() != 0).count();
    ++tally.solved;
  }
}

TEST(QpRandom, SmallProblemsSatisfyKkt) {
  std::mt19937 rng(1);
  Tally tally;
  runBatch(rng, 2000, 5, 30, tally);
  EXPECT_EQ(tally.solved, 2000);
  EXPECT_GT(tally.active_total, 2000);  // the generator really makes constraints bind
  RecordProperty("worst_kkt", std::to_string(tally.worst));
}

TEST(QpRandom, MediumProblemsSatisfyKkt) {
  std::mt19937 rng(2);
  Tally tally;
  runBatch(rng, 800, 30, 90, tally);
  EXPECT_EQ(tally.solved, 800);
  EXPECT_GT(tally.active_total, 8000);
}

TEST(QpRandom, LargeProblemsSatisfyKkt) {
  std::mt19937 rng(3);
  Tally tally;
  runBatch(rng, 200, 90, 150, tally);
  EXPECT_EQ(tally.solved, 200);
  EXPECT_GT(tally.active_total, 4000);
}

}  // namespace
}  // namespace passid::qp
