// Goldfarb-Idnani factors: Cholesky start, Householder column additions, Givens deletions.
#include "passid/qp/active_set_factor.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace passid::qp {

void ActiveSetFactor::resize(int m) {
  cap_ = m;
  m_ = m;
  q_ = 0;
  j_.resize(m, m);
  r_mat_.resize(m, m);
  d_.resize(m);
  z_.resize(m);
  r_.resize(m);
  w_.resize(m);
  v_.resize(m);
}

bool ActiveSetFactor::initialise(Eigen::MatrixXd& hr, int m, double pd_tol) {
  m_ = m;
  q_ = 0;
  z_valid_ = false;
  if (m == 0) return true;
  auto h = hr.topLeftCorner(m, m);
  const double dmax = h.diagonal().maxCoeff();
  if (!(dmax > 0.0)) return false;
  // Left-looking Cholesky, one matrix-vector product per column (at the controller's m ~ 70
  // this beats Eigen's blocked LLT, whose small GEMMs pay their packing):
  // L(j:, j) = (H(j:, j) - L(j:, 0:j) L(j, 0:j)^T) / L(j, j).
  auto row = w_.head(m);
  for (int c = 0; c < m; ++c) {
    auto col = h.col(c).tail(m - c);
    if (c > 0) {
      row.head(c) = h.row(c).head(c).transpose();
      col.noalias() -= h.block(c, 0, m - c, c) * row.head(c);
    }
    const double d = col[0];
    if (!(d > 0.0)) return false;
    const double l = std::sqrt(d);
    col[0] = l;
    if (c + 1 < m) col.tail(m - c - 1) /= l;
  }
  const double dmin = h.diagonal().minCoeff();
  if (!(dmin * dmin > pd_tol * dmax)) return false;
  // J = L^{-T}, upper triangular, column by column: from L^T J = I,
  // J(0:i, i) = -J(0:i, 0:i) L(i, 0:i)^T / L(i, i) (the strictly lower part of J is zero).
  auto j = j_.topLeftCorner(m, m);
  j.setZero();
  for (int i = 0; i < m; ++i) {
    const double inv = 1.0 / h(i, i);
    j(i, i) = inv;
    if (i == 0) continue;
    row.head(i) = h.row(i).head(i).transpose();
    auto jc = j.col(i).head(i);
    jc.noalias() = j.topLeftCorner(i, i) * row.head(i);
    jc *= -inv;
  }
  return true;
}

double ActiveSetFactor::project(const Eigen::VectorXd& n, double& dnorm2, bool steps,
                                const int* idx, int nnz) {
  const int m = m_, q = q_;
  auto j = j_.topLeftCorner(m, m);
  auto d = d_.head(m);
  if (idx != nullptr) {
    // n is zero outside idx: d = J^T n = sum_e n_e J(idx_e, :)^T, nnz row sweeps instead of m.
    d.setZero();
    for (int e = 0; e < nnz; ++e) {
      const int r = idx[e];
      const double s = n[r];
      if (s == 0.0) continue;
      const double* jr = j_.data() + r;
      const Eigen::Index ld = j_.outerStride();
      for (int c = 0; c < m; ++c) d[c] += s * jr[c * ld];
    }
  } else {
    d.noalias() = j.transpose() * n.head(m);
  }
  dnorm2 = d.squaredNorm();
  z_valid_ = steps;
  if (!steps) return q < m ? d.tail(m - q).squaredNorm() : 0.0;
  auto z = z_.head(m);
  if (q < m) {
    z.noalias() = j.rightCols(m - q) * d.tail(m - q);
  } else {
    z.setZero();
  }
  if (q > 0) {
    auto r = r_.head(q);
    r = d.head(q);
    r_mat_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r);
  }
  return q < m ? d.tail(m - q).squaredNorm() : 0.0;
}

void ActiveSetFactor::add() {
  const int m = m_, q = q_;
  const int len = m - q;
  auto d2 = d_.segment(q, len);
  double beta = d2[0];
  if (len > 1) {
    const double alpha = d2.norm();
    beta = d2[0] >= 0.0 ? -alpha : alpha;
    // Householder P = I - v v^T / (v^T v / 2) with v = d2 - beta e1 maps d2 to beta e1.
    auto v = v_.head(len);
    v = d2;
    v[0] -= beta;
    const double vv = v.squaredNorm();
    if (vv > 0.0) {
      auto j2 = j_.block(0, q, m, len);
      auto w = w_.head(m);
      // w = J2 v = J2 d2 - beta J2 e1 = z - beta J(:, q) when project() computed z.
      if (z_valid_) {
        w = z_.head(m) - beta * j_.col(q).head(m);
      } else {
        w.noalias() = j2 * v;
      }
      j2.noalias() -= (2.0 / vv) * w * v.transpose();
    }
  }
  auto rc = r_mat_.col(q);
  rc.head(q) = d_.head(q);
  rc[q] = beta;
  q_ = q + 1;
  z_valid_ = false;
}

void ActiveSetFactor::drop(int k) {
  const int m = m_, q = q_;
  z_valid_ = false;
  for (int c = k; c + 1 < q; ++c) r_mat_.col(c).head(c + 2) = r_mat_.col(c + 1).head(c + 2);
  // R(0:q, k:q-1) is now upper Hessenberg; rotate rows (c, c+1) to clear R(c+1, c).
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
    double* ja = j_.col(c).data();
    double* jb = j_.col(c + 1).data();
    for (int i = 0; i < m; ++i) {
      const double x = ja[i], y = jb[i];
      ja[i] = cs * x + sn * y;
      jb[i] = cs * y - sn * x;
    }
  }
  q_ = q - 1;
}

void ActiveSetFactor::unconstrainedMinimiser(const Eigen::VectorXd& gr, Eigen::VectorXd& y) {
  const int m = m_;
  auto j = j_.topLeftCorner(m, m);
  auto w = w_.head(m);
  w.noalias() = j.transpose() * gr.head(m);
  y.head(m).noalias() = j * w;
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
  auto v = v_.head(q);
  v = -s.head(q);
  r.transpose().solveInPlace(v);  // R^T v = -s
  dyv.noalias() = j_.topLeftCorner(m, q) * v;
  auto uv = u.head(q);
  uv = v;
  r.solveInPlace(uv);  // u = R^{-1} v
}

}  // namespace passid::qp
