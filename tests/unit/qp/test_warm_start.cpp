// Warm starts of passid_qp: same solutions as cold solves, in fewer dual iterations.
#include <gtest/gtest.h>

#include "passid/qp/solver.hpp"
#include "qp_test_utils.hpp"

namespace passid::qp {
namespace {

// Data moved by a relative perturbation eps (the next control tick).
Problem perturbed(const Problem& p, std::mt19937& rng, double eps) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Problem q = p;
  for (int j = 0; j < q.C.cols(); ++j)
    for (int i = 0; i < q.C.rows(); ++i) q.C(i, j) *= 1.0 + eps * gauss(rng);
  for (int i = 0; i < q.g.size(); ++i) q.g[i] += eps * gauss(rng) * (1.0 + std::abs(q.g[i]));
  for (int i = 0; i < q.b.size(); ++i) q.b[i] += eps * gauss(rng);
  return q;
}

TEST(QpWarmStart, SameProblemNeedsNoDualIteration) {
  std::mt19937 rng(71);
  Solver solver;
  Settings warm;
  warm.warm_start = true;
  for (int t = 0; t < 100; ++t) {
    test::RandomSpec spec;
    spec.n = 10 + t % 60;
    spec.n_eq = t % 8;
    spec.n_ineq = 2 * spec.n;
    const Problem p = test::randomProblem(rng, spec);
    ASSERT_EQ(solver.solve(p), Status::Optimal);
    const Result cold = solver.result();
    ASSERT_EQ(solver.solve(p, warm), Status::Optimal);
    const Result& r = solver.result();
    EXPECT_EQ(r.iterations, 0) << "trial " << t;
    EXPECT_LE((r.x - cold.x).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + cold.x.cwiseAbs().maxCoeff()));
    EXPECT_EQ(r.active_ineq, cold.active_ineq);
    EXPECT_LE(test::kktResidual(p, r).worst(), 1e-9);
  }
}

TEST(QpWarmStart, PerturbedProblemsSameSolutionFewerIterations) {
  std::mt19937 rng(81);
  Solver warm_solver, cold_solver;
  Settings warm;
  warm.warm_start = true;
  long cold_total = 0, warm_total = 0;
  int warm_fewer = 0, trials = 0;
  for (int t = 0; t < 40; ++t) {
    test::RandomSpec spec;
    spec.n = 20 + t % 50;
    spec.n_eq = t % 10;
    spec.n_ineq = 2 * spec.n;
    Problem p = test::randomProblem(rng, spec);
    ASSERT_EQ(warm_solver.solve(p), Status::Optimal);
    for (int tick = 0; tick < 10; ++tick, ++trials) {
      p = perturbed(p, rng, 1e-3);
      ASSERT_EQ(cold_solver.solve(p), Status::Optimal);
      ASSERT_EQ(warm_solver.solve(p, warm), Status::Optimal);
      const Result& c = cold_solver.result();
      const Result& w = warm_solver.result();
      EXPECT_LE((w.x - c.x).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + c.x.cwiseAbs().maxCoeff()));
      EXPECT_NEAR(w.objective, c.objective, 1e-9 * (1.0 + std::abs(c.objective)));
      EXPECT_LE(test::kktResidual(p, w).worst(), 1e-9);
      cold_total += c.iterations;
      warm_total += w.iterations;
      warm_fewer += w.iterations < c.iterations;
    }
  }
  EXPECT_LT(warm_total * 5, cold_total) << "warm " << warm_total << " cold " << cold_total;
  EXPECT_GT(warm_fewer, trials * 9 / 10);
}

TEST(QpWarmStart, WrongSeedStillGivesTheOptimum) {
  std::mt19937 rng(91);
  std::uniform_int_distribution<int> side(-1, 1);
  Solver solver, reference;
  Settings warm;
  warm.warm_start = true;
  for (int t = 0; t < 100; ++t) {
    test::RandomSpec spec;
    spec.n = 8 + t % 40;
    spec.n_eq = t % 5;
    spec.n_ineq = 2 * spec.n;
    const Problem p = test::randomProblem(rng, spec);
    ASSERT_EQ(reference.solve(p), Status::Optimal);
    solver.resize(spec.n, spec.n_eq, spec.n_ineq, spec.bounds);
    Eigen::VectorXi ineq(spec.n_ineq), bound(spec.bounds ? spec.n : 0);
    for (int i = 0; i < ineq.size(); ++i) ineq[i] = side(rng);
    for (int i = 0; i < bound.size(); ++i) bound[i] = side(rng);
    ASSERT_TRUE(solver.warmStart(ineq, bound));
    ASSERT_EQ(solver.solve(p, warm), Status::Optimal) << "trial " << t;
    EXPECT_LE((solver.result().x - reference.result().x).cwiseAbs().maxCoeff(),
              1e-8 * (1.0 + reference.result().x.cwiseAbs().maxCoeff()));
    EXPECT_LE(test::kktResidual(p, solver.result()).worst(), 1e-9);
  }
  EXPECT_FALSE(solver.warmStart(Eigen::VectorXi::Zero(3), Eigen::VectorXi::Zero(2)));
}

}  // namespace
}  // namespace passid::qp
