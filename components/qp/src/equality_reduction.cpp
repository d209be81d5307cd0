// Elimination of A x = b by variable reduction (row-ordered LU, null-space basis [-T; I]).
#include "passid/qp/equality_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace passid::qp {

void EqualityReduction::resize(int n_max, int p_max) {
  n_max_ = n_max;
  p_max_ = p_max;
  n_ = n_max;
  p_ = 0;
  k_ = 0;
  at_.resize(n_max, p_max);
  c_.resize(p_max);
  row_scale_.resize(p_max);
  rowperm_.resize(p_max);
  colperm_.resize(n_max);
  position_.resize(n_max);
  const int kmax = std::min(n_max, p_max);
  tt_.resize(n_max, kmax);
  d_.resize(kmax);
  hp_.resize(n_max, n_max);
  hz_.resize(n_max, n_max);
  hr_.resize(n_max, n_max);
  gr_.resize(n_max);
  work_n_.resize(n_max);
  work_k_.resize(std::max(kmax, 1));
}

bool EqualityReduction::factor(const Eigen::Ref<const Eigen::MatrixXd>& A,
                               const Eigen::Ref<const Eigen::VectorXd>& b, double rank_tol) {
  p_ = static_cast<int>(A.rows());
  if (p_ > 0) n_ = static_cast<int>(A.cols());
  if (n_ > n_max_ || p_ > p_max_) return false;
  if (p_ > 0) at_.topLeftCorner(n_, p_) = A.transpose();
  return eliminate(b, rank_tol);
}

bool EqualityReduction::eliminate(const Eigen::Ref<const Eigen::VectorXd>& b, double rank_tol) {
  for (int s = 0; s < n_; ++s) colperm_[s] = s;
  for (int j = 0; j < p_; ++j) rowperm_[j] = j;
  k_ = 0;
  if (p_ > 0) {
    auto at = at_.topLeftCorner(n_, p_);
    c_.head(p_) = b;
    // Rows are taken in their given order; each pivots on its largest remaining coefficient
    // (partial pivoting over the variables). A row whose remaining coefficients are all below
    // rank_tol * (its own largest coefficient) is redundant and moved behind the pivots.
    for (int j = 0; j < p_; ++j) row_scale_[j] = at.col(j).cwiseAbs().maxCoeff();
    int last = p_;
    while (k_ < last) {
      const int s = k_;
      // Largest magnitude: a vectorised max, then the first position holding it.
      Eigen::Index pi = 0;
      double best = 0.0;
      if (s < n_) {
        auto col = at.col(s).tail(n_ - s);
        best = col.cwiseAbs().maxCoeff();
        while (std::abs(col[pi]) != best && pi + 1 < col.size()) ++pi;
      }
      if (!(best > rank_tol * row_scale_[s])) {
        --last;
        if (last != s) {
          at.col(s).swap(at.col(last));
          std::swap(c_[s], c_[last]);
          std::swap(rowperm_[s], rowperm_[last]);
          std::swap(row_scale_[s], row_scale_[last]);
        }
        continue;
      }
      pi += s;
      if (pi != s) {
        at.row(s).swap(at.row(pi));
        std::swap(colperm_[s], colperm_[pi]);
      }
      const double pivot = at(s, s);
      const int rest = n_ - s - 1;
      for (int j = s + 1; j < p_; ++j) {
        const double f = at(s, j) / pivot;
        at(s, j) = f;
        if (f == 0.0) continue;
        if (rest > 0) at.col(j).tail(rest) -= f * at.col(s).tail(rest);
        c_[j] -= f * c_[s];
      }
      k_ = s + 1;
    }
    // Redundant rows must be consistent.
    const double bscale = 1.0 + b.cwiseAbs().maxCoeff();
    for (int j = k_; j < p_; ++j)
      if (std::abs(c_[j]) > 1e-9 * bscale) return false;
  }
  for (int s = 0; s < n_; ++s) position_[colperm_[s]] = s;
  identity_from_ = n_;
  while (identity_from_ > 0 && colperm_[identity_from_ - 1] == identity_from_ - 1) --identity_from_;
  const int m = n_ - k_;
  if (k_ > 0) {
    // at_ holds U11^T (lower) and U12^T: T^T = U12^T U11^{-T}, i.e. T^T U11^T = U12^T.
    auto u11t = at_.topLeftCorner(k_, k_);
    auto tt = tt_.topLeftCorner(m, k_);
    tt = at_.block(k_, 0, m, k_);
    u11t.triangularView<Eigen::Lower>().solveInPlace<Eigen::OnTheRight>(tt);
    auto d = d_.head(k_);
    d = c_.head(k_);
    u11t.transpose().triangularView<Eigen::Upper>().solveInPlace(d);
  }
  return true;
}

void EqualityReduction::reduce(const Eigen::Ref<const Eigen::MatrixXd>& H,
                               const Eigen::Ref<const Eigen::VectorXd>& g, double delta) {
  const int n = n_, k = k_, m = n_ - k_;
  // Lower triangle of Hp from the lower triangle of H (the only part read), plus the upper
  // triangle of the small pivot block Hp_BB, which enters a general product.
  // From position identity_from_ on the permutation is the identity: there column b of Hp is a
  // contiguous piece of column jb of H whenever jb <= b.
  auto hp = hp_.topLeftCorner(n, n);
  for (int b = 0; b < n; ++b) {
    const int jb = colperm_[b];
    double* out = hp.col(b).data();
    const int tail = jb <= std::max(b, identity_from_) ? std::max(b, identity_from_) : n;
    for (int a = b; a < tail; ++a) {
      const int ja = colperm_[a];
      out[a] = ja >= jb ? H(ja, jb) : H(jb, ja);
    }
    if (tail < n) hp.col(b).segment(tail, n - tail) = H.col(jb).segment(tail, n - tail);
    out[b] += delta;
  }
  if (k > 1) {
    auto hbb = hp.topLeftCorner(k, k);
    hbb.triangularView<Eigen::StrictlyUpper>() = hbb.transpose();
  }
  auto w = work_n_.head(n);
  for (int s = 0; s < n; ++s) w[s] = g[colperm_[s]];
  auto hr = hr_.topLeftCorner(m, m);
  auto gr = gr_.head(m);
  if (k == 0) {
    hr = hp;
    gr = w;
    return;
  }
  auto tt = tt_.topLeftCorner(m, k);
  // Z^T Hp Z = Hp_NN - Hp_NB T - T^T Hp_BN + T^T Hp_BB T = Hp_NN + T^T E + E^T T with
  // E^T = 1/2 T^T Hp_BB - Hp_NB: a symmetric rank-2k update, lower triangle only.
  hr.triangularView<Eigen::Lower>() = hp.bottomRightCorner(m, m);
  if (4 * k <= n) {
    // One rank-2k product [T^T E^T] [E^T T^T]^T instead of two rank-k ones.
    auto p1 = hz_.block(0, 0, m, 2 * k), p2 = hz_.block(0, 2 * k, m, 2 * k);
    auto et = p1.rightCols(k);
    et.noalias() = tt * hp.topLeftCorner(k, k);
    et *= 0.5;
    et -= hp.block(k, 0, m, k);
    p1.leftCols(k) = tt;
    p2.leftCols(k) = et;
    p2.rightCols(k) = tt;
    hr.triangularView<Eigen::Lower>() += p1 * p2.transpose();
  } else {
    auto et = hz_.topLeftCorner(m, k);
    et.noalias() = tt * hp.topLeftCorner(k, k);
    et *= 0.5;
    et -= hp.block(k, 0, m, k);
    hr.triangularView<Eigen::Lower>() += tt * et.transpose();
    hr.triangularView<Eigen::Lower>() += et * tt.transpose();
  }
  // gp + Hp [d; 0], projected.
  w.noalias() += hp.leftCols(k) * d_.head(k);
  gr = w.tail(m);
  gr.noalias() -= tt * w.head(k);
}

void EqualityReduction::expand(const Eigen::Ref<const Eigen::VectorXd>& y,
                               Eigen::Ref<Eigen::VectorXd> x) {
  const int k = k_, m = n_ - k_;
  for (int s = 0; s < m; ++s) x[colperm_[k + s]] = y[s];
  if (k == 0) return;
  auto xb = work_k_.head(k);
  xb.noalias() = tt_.topLeftCorner(m, k).transpose() * y.head(m);
  for (int s = 0; s < k; ++s) x[colperm_[s]] = d_[s] - xb[s];
}

void EqualityReduction::reduceNormal(const Eigen::Ref<const Eigen::VectorXd>& c,
                                     Eigen::Ref<Eigen::VectorXd> out) {
  const int k = k_, m = n_ - k_;
  for (int s = 0; s < m; ++s) out[s] = c[colperm_[k + s]];
  if (k == 0) return;
  auto ck = work_k_.head(k);
  for (int s = 0; s < k; ++s) ck[s] = c[colperm_[s]];
  out.head(m).noalias() -= tt_.topLeftCorner(m, k) * ck;
}

void EqualityReduction::reduceSparse(const int* cols, const double* vals, int nnz,
                                     Eigen::Ref<Eigen::VectorXd> out) {
  const int k = k_, m = n_ - k_;
  out.head(m).setZero();
  for (int e = 0; e < nnz; ++e) {
    const int s = position_[cols[e]];
    if (s >= k)
      out[s - k] += vals[e];
    else
      out.head(m) -= vals[e] * tt_.col(s).head(m);
  }
}

void EqualityReduction::reduceUnit(int j, Eigen::Ref<Eigen::VectorXd> out) const {
  const int k = k_, m = n_ - k_;
  const int s = position_[j];
  if (s >= k) {
    out.head(m).setZero();
    out[s - k] = 1.0;
  } else {
    out.head(m) = -tt_.col(s).head(m);
  }
}

void EqualityReduction::multipliers(const Eigen::Ref<const Eigen::VectorXd>& v,
                                    Eigen::Ref<Eigen::VectorXd> y) {
  y.head(p_).setZero();
  const int k = k_;
  if (k == 0) return;
  auto w = work_k_.head(k);
  for (int s = 0; s < k; ++s) w[s] = -v[colperm_[s]];
  auto sq = at_.topLeftCorner(k, k);
  sq.triangularView<Eigen::Lower>().solveInPlace(w);
  sq.triangularView<Eigen::UnitUpper>().solveInPlace(w);
  for (int j = 0; j < k; ++j) y[rowperm_[j]] = w[j];
}

}  // namespace passid::qp
