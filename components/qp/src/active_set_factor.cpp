// Goldfarb-Idnani factors: Cholesky start, Householder column additions, Givens deletions.
#include "passid/qp/active_set_factor.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace passid::qp {
namespace {

// X = L^{-1} for a lower-triangular L by 2 x 2 blocks (X21 = -X22 L21 X11), so that most of
// the m^3/6 work runs as matrix products; small blocks by column sweeps. Only the lower
// triangle of X is written. tmp: scratch of at least m x m.
void invertLower(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> X,
                 Eigen::Ref<Eigen::MatrixXd> tmp) {
  const Eigen::Index m = L.rows();
  if (m <= 16) {
    for (Eigen::Index i = 0; i < m; ++i) {
      auto xc = X.col(i);
      xc.segment(i, m - i).setZero();
      xc[i] = 1.0;
      for (Eigen::Index k = i; k < m; ++k) {
        const double v = xc[k] / L(k, k);
        xc[k] = v;
        if (v != 0.0 && k + 1 < m) xc.tail(m - k - 1) -= v * L.col(k).tail(m - k - 1);
      }
    }
    return;
  }
  const Eigen::Index h = m / 2, r = m - h;
  invertLower(L.topLeftCorner(h, h), X.topLeftCorner(h, h), tmp);
  invertLower(L.bottomRightCorner(r, r), X.bottomRightCorner(r, r), tmp);
  auto t = tmp.topLeftCorner(r, h);
  t.noalias() = L.bottomLeftCorner(r, h) * X.topLeftCorner(h, h).triangularView<Eigen::Lower>();
  auto x21 = X.bottomLeftCorner(r, h);
  x21.noalias() = X.bottomRightCorner(r, r).triangularView<Eigen::Lower>() * t;
  x21 = -x21;
}

}  // namespace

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
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(h);
  if (llt.info() != Eigen::Success) return false;
  const double dmin = h.diagonal().minCoeff();
  if (!(dmin * dmin > pd_tol * dmax)) return false;
  // X = L^{-1} (lower triangular), then J = X^T.
  auto x = r_mat_.topLeftCorner(m, m);  // scratch; R is empty at this point
  invertLower(h, x, j_.topLeftCorner(m, m));
  auto j = j_.topLeftCorner(m, m);
  for (int i = 0; i < m; ++i) {
    double* jc = j.col(i).data();
    for (int r = 0; r <= i; ++r) jc[r] = x(i, r);
    for (int r = i + 1; r < m; ++r) jc[r] = 0.0;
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
