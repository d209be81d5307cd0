// Hock-Schittkowski QPs with published optima (HS21, HS35, HS51, HS52, HS53, HS76, HS118).
#include <gtest/gtest.h>

#include "passid/qp/solver.hpp"
#include "qp_test_utils.hpp"

namespace passid::qp {
namespace {

// Equality rows of HS51/HS52/HS53 (with right-hand side b).
void hs5xEqualities(Problem& p, const Eigen::Vector3d& b) {
  p.A.setZero(3, 5);
  p.A(0, 0) = 1, p.A(0, 1) = 3;
  p.A(1, 2) = 1, p.A(1, 3) = 1, p.A(1, 4) = -2;
  p.A(2, 1) = 1, p.A(2, 4) = -1;
  p.b = b;
}

// 1/2 x^T H x + g^T x + c for the objectives written as sums of squares of affine terms.
void addSquare(Problem& p, const Eigen::VectorXd& a, double c0, double& constant) {
  p.H += 2.0 * a * a.transpose();
  p.g += 2.0 * c0 * a;
  constant += c0 * c0;
}

Problem emptyProblem(int n) {
  Problem p;
  p.H.setZero(n, n);
  p.g.setZero(n);
  p.A.resize(0, n);
  p.b.resize(0);
  p.C.resize(0, n);
  p.l.resize(0);
  p.u.resize(0);
  return p;
}

void expectSolved(const Problem& p, double constant, double f_star, const Eigen::VectorXd& x_star,
                  double x_tol = 1e-7) {
  Solver solver;
  ASSERT_EQ(solver.solve(p), Status::Optimal);
  const Result& r = solver.result();
  EXPECT_NEAR(r.objective + constant, f_star, 1e-8 * (1.0 + std::abs(f_star)));
  EXPECT_LE((r.x - x_star).cwiseAbs().maxCoeff(), x_tol) << r.x.transpose();
  EXPECT_LE(test::kktResidual(p, r).worst(), 1e-9);
}

TEST(QpTextbook, HS21) {
  Problem p = emptyProblem(2);
  p.H.diagonal() << 0.02, 2.0;  // 0.01 x1^2 + x2^2 - 100
  p.C.resize(1, 2);
  p.C << 10.0, -1.0;  // 10 x1 - x2 >= 10
  p.l.setConstant(1, 10.0);
  p.u.setConstant(1, kInf);
  p.x_lo.resize(2);
  p.x_hi.resize(2);
  p.x_lo << 2.0, -50.0;
  p.x_hi << 50.0, 50.0;
  Eigen::VectorXd x(2);
  x << 2.0, 0.0;
  expectSolved(p, -100.0, -99.96, x);
}

TEST(QpTextbook, HS35) {
  Problem p = emptyProblem(3);
  p.H << 4, 2, 2, 2, 4, 0, 2, 0, 2;
  p.g << -8, -6, -4;
  p.C.resize(1, 3);
  p.C << 1, 1, 2;  // x1 + x2 + 2 x3 <= 3
  p.l.setConstant(1, -kInf);
  p.u.setConstant(1, 3.0);
  p.x_lo.setZero(3);
  p.x_hi.setConstant(3, kInf);
  expectSolved(p, 9.0, 1.0 / 9.0, Eigen::Vector3d(4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0));
}

// (x1 - x2)^2 + (x2 + x3 - 2)^2 + (x4 - 1)^2 + (x5 - 1)^2, or (4 x1 - x2)^2 + ... for HS52.
Problem hs5xObjective(bool hs52, double& constant) {
  Problem p = emptyProblem(5);
  Eigen::VectorXd a(5);
  a << (hs52 ? 4.0 : 1.0), -1, 0, 0, 0;
  addSquare(p, a, 0.0, constant);
  a << 0, 1, 1, 0, 0;
  addSquare(p, a, -2.0, constant);
  a << 0, 0, 0, 1, 0;
  addSquare(p, a, -1.0, constant);
  a << 0, 0, 0, 0, 1;
  addSquare(p, a, -1.0, constant);
  return p;
}

TEST(QpTextbook, HS51) {
  double constant = 0.0;
  Problem p = hs5xObjective(false, constant);
  hs5xEqualities(p, Eigen::Vector3d(4.0, 0.0, 0.0));
  expectSolved(p, constant, 0.0, Eigen::VectorXd::Ones(5));
}

TEST(QpTextbook, HS52) {
  double constant = 0.0;
  Problem p = hs5xObjective(true, constant);
  hs5xEqualities(p, Eigen::Vector3d::Zero());
  Eigen::VectorXd x(5);
  x << -33.0, 11.0, 180.0, -158.0, 11.0;
  expectSolved(p, constant, 1859.0 / 349.0, x / 349.0);
}

TEST(QpTextbook, HS53) {
  double constant = 0.0;
  Problem p = hs5xObjective(false, constant);
  hs5xEqualities(p, Eigen::Vector3d::Zero());
  p.x_lo.setConstant(5, -10.0);
  p.x_hi.setConstant(5, 10.0);
  Eigen::VectorXd x(5);
  x << -33.0, 11.0, 27.0, -5.0, 11.0;
  expectSolved(p, constant, 176.0 / 43.0, x / 43.0);
}

TEST(QpTextbook, HS76) {
  Problem p = emptyProblem(4);
  // x1^2 + 0.5 x2^2 + x3^2 + 0.5 x4^2 - x1 x3 + x3 x4 - x1 - 3 x2 + x3 - x4
  p.H << 2, 0, -1, 0, 0, 1, 0, 0, -1, 0, 2, 1, 0, 0, 1, 1;
  p.g << -1, -3, 1, -1;
  p.C.resize(3, 4);
  p.C << 1, 2, 1, 1, 3, 1, 2, -1, 0, 1, 4, 0;
  p.l = Eigen::Vector3d(-kInf, -kInf, 1.5);
  p.u = Eigen::Vector3d(5.0, 4.0, kInf);
  p.x_lo.setZero(4);
  p.x_hi.setConstant(4, kInf);
  Eigen::VectorXd x(4);
  x << 3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0;
  expectSolved(p, 0.0, -103.0 / 22.0, x);
}

TEST(QpTextbook, HS118) {
  Problem p = emptyProblem(15);
  const double lin[3] = {2.3, 1.7, 2.2}, quad[3] = {1e-4, 1e-4, 1.5e-4};
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i < 3; ++i) {
      p.H(3 * k + i, 3 * k + i) = 2.0 * quad[i];
      p.g[3 * k + i] = lin[i];
    }
  p.C.setZero(17, 15);
  p.l.resize(17);
  p.u.resize(17);
  int row = 0;
  const double hi[3] = {6.0, 7.0, 6.0};  // 0 <= x(3j+i) - x(3j-3+i) + 7 <= 13 / 14 / 13
  for (int j = 1; j < 5; ++j)
    for (int i = 0; i < 3; ++i, ++row) {
      p.C(row, 3 * j + i) = 1.0;
      p.C(row, 3 * j - 3 + i) = -1.0;
      p.l[row] = -7.0;
      p.u[row] = hi[i];
    }
  const double demand[5] = {60, 50, 70, 85, 100};
  for (int k = 0; k < 5; ++k, ++row) {
    p.C.block(row, 3 * k, 1, 3).setOnes();
    p.l[row] = demand[k];
    p.u[row] = kInf;
  }
  p.x_lo.setZero(15);
  p.x_hi.resize(15);
  p.x_lo.head(3) << 8, 43, 3;
  p.x_hi.head(3) << 21, 57, 16;
  for (int k = 1; k < 5; ++k) p.x_hi.segment(3 * k, 3) << 90, 120, 60;
  Eigen::VectorXd x(15);
  x << 8, 49, 3, 1, 56, 0, 1, 63, 6, 3, 70, 12, 5, 77, 18;
  // The published optimum 664.82045 is rounded; compare with the value at the published point.
  const double f_star = 0.5 * x.dot(p.H * x) + p.g.dot(x);
  EXPECT_NEAR(f_star, 664.82045, 1e-4);
  expectSolved(p, 0.0, f_star, x);
}

}  // namespace
}  // namespace passid::qp
