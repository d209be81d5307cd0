// Goldfarb-Idnani factors in product form: Cholesky start, Gram-Schmidt additions, Givens drops.
#include "passid/qp/active_set_factor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace passid::qp {
namespace {

// Daniel-Gragg-Kaufman-Stewart criterion: a second Gram-Schmidt pass when the first one removed
// more than half of the vector's squared norm ("twice is enough").
constexpr double kReorthogonalise = 0.5;
// Column panels of the products with the triangular J: the zeros below the diagonal are skipped
// panel by panel, which at m ~ 70 beats both the dense product and Eigen's triangular one
// (0.16 against 0.24 and 0.5 us for J x, tests/benchmarks/README.md).
constexpr int kPanel = 16;

}  // namespace

void ActiveSetFactor::resize(int m) {
  m_ = m;
  q_ = 0;
  l_.resize(m, m);
  j_.resize(m, m);
  jt_.resize(m, m);
  q1_.resize(m, m);
  r_mat_.resize(m, m);
  b_.resize(m);
  d1_.resize(m);
  c_.resize(m);
  z_.resize(m);
  r_.resize(m);
  w_.resize(m);
}

bool ActiveSetFactor::initialise(const Eigen::MatrixXd& hr, int m, double pd_tol) {
  m_ = m;
  q_ = 0;
  if (m == 0) return true;
  auto h = hr.topLeftCorner(m, m);
  const double dmax = h.diagonal().maxCoeff();
  if (!(dmax > 0.0)) return false;
  // Left-looking Cholesky, one matrix-vector product per column (at the controller's m ~ 70
  // this beats Eigen's blocked LLT, whose small GEMMs pay their packing):
  // L(j:, j) = (H(j:, j) - L(j:, 0:j) L(j, 0:j)^T) / L(j, j).
  auto l = l_.topLeftCorner(m, m);
  auto row = w_.head(m);
  double dmin = std::numeric_limits<double>::infinity();
  for (int c = 0; c < m; ++c) {
    auto col = l.col(c).tail(m - c);
    col = h.col(c).tail(m - c);
    if (c > 0) {
      row.head(c) = l.row(c).head(c).transpose();
      col.noalias() -= l.block(c, 0, m - c, c) * row.head(c);
    }
    const double d = col[0];
    if (!(d > 0.0)) return false;
    dmin = std::min(dmin, d);
    const double root = std::sqrt(d);
    col[0] = root;
    if (c + 1 < m) col.tail(m - c - 1) /= root;
  }
  if (!(dmin > pd_tol * dmax)) return false;  // L_ii^2 > pd_tol max(Hr_ii)
  // J = L^-T, upper triangular, column by column: from L^T J = I,
  // J(0:i, i) = -J(0:i, 0:i) L(i, 0:i)^T / L(i, i) (the strictly lower part of J is zero).
  // The solves with L of every iteration are then matrix-vector products, which pipeline where
  // a substitution waits on each previous entry.
  auto j = j_.topLeftCorner(m, m);
  j.setZero();
  for (int i = 0; i < m; ++i) {
    const double inv = 1.0 / l(i, i);
    j(i, i) = inv;
    if (i == 0) continue;
    row.head(i) = l.row(i).head(i).transpose();
    auto jc = j.col(i).head(i);
    jc.setZero();
    for (int c0 = 0; c0 < i; c0 += kPanel) {
      const int w = std::min(kPanel, i - c0);
      jc.head(c0 + w).noalias() += j.block(0, c0, c0 + w, w) * row.segment(c0, w);
    }
    jc *= -inv;
  }
  // Its transpose L^-1 as well: the rows of J0 that a sparse normal selects are then contiguous.
  jt_.topLeftCorner(m, m) = j.transpose();
  return true;
}

void ActiveSetFactor::applyJ(const Eigen::VectorXd& x, Eigen::VectorXd& out) const {
  const int m = m_;
  out.head(m).setZero();
  for (int c0 = 0; c0 < m; c0 += kPanel) {
    const int w = std::min(kPanel, m - c0);
    out.head(c0 + w).noalias() += j_.block(0, c0, c0 + w, w) * x.segment(c0, w);
  }
}

void ActiveSetFactor::solveR(Eigen::VectorXd& x, int q) const {
  // Back substitution by columns (axpy form): at q ~ 20 a plain loop beats Eigen's blocked
  // triangular solve, whose panels do not pay at that size.
  for (int j = q - 1; j >= 0; --j) {
    x[j] /= r_mat_(j, j);
    if (j > 0) x.head(j).noalias() -= x[j] * r_mat_.col(j).head(j);
  }
}

double ActiveSetFactor::project(const Eigen::VectorXd& n, double& dnorm2, bool steps,
                                const int* idx, int nnz) {
  const int m = m_, q = q_;
  // b = L^-1 n = J^T n; for a sparse n the sum of its rows of J (row r is zero left of r).
  auto b = b_.head(m);
  if (idx != nullptr) {
    b.setZero();
    for (int e = 0; e < nnz; ++e) {
      const int r = idx[e];
      const double s = n[r];
      if (s != 0.0) b.tail(m - r).noalias() += s * jt_.col(r).segment(r, m - r);
    }
  } else {
    b.noalias() = j_.topLeftCorner(m, m).transpose() * n.head(m);
  }
  dnorm2 = b.squaredNorm();
  // d1 = Q1^T b, b <- b - Q1 d1 (twice when the first pass cancelled most of b).
  double perp2 = dnorm2;
  if (q > 0) {
    auto q1 = q1_.topLeftCorner(m, q);
    auto d1 = d1_.head(q);
    d1.noalias() = q1.transpose() * b;
    b.noalias() -= q1 * d1;
    perp2 = b.squaredNorm();
    if (perp2 < kReorthogonalise * dnorm2) {
      auto c = c_.head(q);
      c.noalias() = q1.transpose() * b;
      b.noalias() -= q1 * c;
      d1 += c;
      perp2 = b.squaredNorm();
    }
  }
  if (!steps) return perp2;
  applyJ(b_, z_);
  if (q > 0) {
    r_.head(q) = d1_.head(q);
    solveR(r_, q);
  }
  return perp2;
}

void ActiveSetFactor::add() {
  const int m = m_, q = q_;
  const double norm = b_.head(m).norm();
  q1_.col(q).head(m) = b_.head(m) / norm;
  auto rc = r_mat_.col(q);
  rc.head(q) = d1_.head(q);
  rc[q] = norm;
  q_ = q + 1;
}

void ActiveSetFactor::drop(int k) {
  const int m = m_, q = q_;
  for (int c = k; c + 1 < q; ++c) r_mat_.col(c).head(c + 2) = r_mat_.col(c + 1).head(c + 2);
  // R(0:q, k:q-1) is now upper Hessenberg; rotate rows (c, c+1) to clear R(c+1, c), and columns
  // (c, c+1) of Q1 alike so that Q1 R stays L^-1 N. The last column of Q1 then leaves.
  for (int c = k; c + 1 < q; ++c) {
    const double a = r_mat_(c, c), b = r_mat_(c + 1, c);
    const double h = std::hypot(a, b);
    if (h == 0.0) continue;
    const double cs = a / h, sn = b / h;
    r_mat_(c, c) = h;
    r_mat_(c + 1, c) = 0.0;
    for (int col = c + 1; col + 1 < q; ++col) {
      const double x = r_mat_(c, col), y = r_mat_(c + 1, col);
      r_mat_(c, col) = cs * x + sn * y;
      r_mat_(c + 1, col) = cs * y - sn * x;
    }
    double* qa = q1_.col(c).data();
    double* qb = q1_.col(c + 1).data();
    for (int i = 0; i < m; ++i) {
      const double x = qa[i], y = qb[i];
      qa[i] = cs * x + sn * y;
      qb[i] = cs * y - sn * x;
    }
  }
  q_ = q - 1;
}

void ActiveSetFactor::unconstrainedMinimiser(const Eigen::VectorXd& gr, Eigen::VectorXd& y) {
  const int m = m_;
  if (m == 0) return;
  w_.head(m).noalias() = j_.topLeftCorner(m, m).transpose() * gr.head(m);
  applyJ(w_, y);
  y.head(m) = -y.head(m);
}

void ActiveSetFactor::equalityStep(const Eigen::VectorXd& s, Eigen::VectorXd& dy,
                                   Eigen::VectorXd& u) {
  const int m = m_, q = q_;
  auto dyv = dy.head(m);
  if (q == 0) {
    dyv.setZero();
    return;
  }
  auto r = r_mat_.topLeftCorner(q, q).triangularView<Eigen::Upper>();
  auto v = c_.head(q);
  v = -s.head(q);
  r.transpose().solveInPlace(v);  // R^T v = -s
  w_.head(m).noalias() = q1_.topLeftCorner(m, q) * v;
  applyJ(w_, dy);  // dy = J(:, 0:q) v = L^-T Q1 v
  auto uv = u.head(q);
  uv = v;
  solveR(u, q);  // u = R^-1 v
}

}  // namespace passid::qp
