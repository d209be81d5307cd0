// The Goldfarb-Idnani factors against dense linear algebra: n = Hr z + N r after adds and drops.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "passid/qp/active_set_factor.hpp"
#include "qp_test_utils.hpp"

namespace passid::qp {
namespace {

// For the active normals N (columns), the factors split any n as n = Hr z + N r with N^T z = 0
// (z = J2 J2^T n, r = R^-1 J1^T n), and n^T z = |d2|^2. Checked with Eigen's dense solves only,
// after a random sequence of additions and deletions (Gram-Schmidt additions, Givens deletions),
// with Hessians conditioned up to 1e8 and normals close to dependent.
TEST(QpActiveSetFactor, SplitsANormalAsTheDenseKktSystemDoes) {
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checks = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 5 + trial % 60;
    const Eigen::MatrixXd q =
        Eigen::HouseholderQR<Eigen::MatrixXd>(test::gaussianMatrix(rng, m, m)).householderQ();
    Eigen::VectorXd eig(m);
    for (int i = 0; i < m; ++i) eig[i] = std::pow(10.0, 8.0 * unit(rng));
    const Eigen::MatrixXd hr = q * eig.asDiagonal() * q.transpose();
    ActiveSetFactor f;
    f.resize(m);
    ASSERT_TRUE(f.initialise(hr, m, 1e-14));
    std::vector<Eigen::VectorXd> active;
    for (int step = 0; step < 3 * m; ++step) {
      const bool drop = !active.empty() && (f.active() == m - 1 || unit(rng) < 0.35);
      if (drop) {
        const int k = static_cast<int>(unit(rng) * active.size()) % static_cast<int>(active.size());
        f.drop(k);
        active.erase(active.begin() + k);
      } else {
        Eigen::VectorXd n = test::gaussianMatrix(rng, m, 1);
        // Every fourth normal nearly a combination of the active ones (1e-6 off).
        if (!active.empty() && step % 4 == 0) {
          n = 1e-6 * n;
          for (const auto& a : active) n += unit(rng) * a;
        }
        double dn2 = 0.0;
        const double z2 = f.project(n, dn2);
        if (!(z2 > 1e-20 * dn2)) continue;
        f.add();
        active.push_back(n);
      }
      // Check on a fresh random normal.
      const int qa = f.active();
      ASSERT_EQ(qa, static_cast<int>(active.size()));
      Eigen::MatrixXd N(m, qa);
      for (int i = 0; i < qa; ++i) N.col(i) = active[i];
      const Eigen::VectorXd n = test::gaussianMatrix(rng, m, 1);
      double dn2 = 0.0;
      const double z2 = f.project(n, dn2);
      const Eigen::VectorXd z = f.z().head(m);
      const Eigen::VectorXd r = f.r().head(qa);
      // Dense KKT: [Hr N; N^T 0] [z; r] = [n; 0].
      Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(m + qa, m + qa);
      kkt.topLeftCorner(m, m) = hr;
      kkt.topRightCorner(m, qa) = N;
      kkt.bottomLeftCorner(qa, m) = N.transpose();
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m + qa);
      rhs.head(m) = n;
      const Eigen::VectorXd residual = kkt * (Eigen::VectorXd(m + qa) << z, r).finished() - rhs;
      const double scale = n.norm() + hr.norm() * z.norm() + N.norm() * r.norm();
      EXPECT_LE(residual.norm(), 1e-9 * scale) << "m " << m << " q " << qa << " step " << step;
      EXPECT_NEAR(n.dot(z), z2, 1e-9 * (std::abs(z2) + n.norm() * z.norm()));
      ++checks;
    }
  }
  EXPECT_GT(checks, 2000);
}

}  // namespace
}  // namespace passid::qp
