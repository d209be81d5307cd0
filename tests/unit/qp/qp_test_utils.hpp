// Test helpers for passid_qp: random feasible convex QPs and a scaled KKT residual check.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "passid/qp/problem.hpp"

namespace passid::qp::test {

struct RandomSpec {
  int n = 10, n_eq = 2, n_ineq = 10;
  bool bounds = true;
  double cond_log10 = 2.0;    // spread of Hessian eigenvalues
  bool redundant_eq = false;  // append a linear combination of the equality rows
  double equal_rows = 0.0;    // fraction of rows of C with l == u
  double sparse_rows = 0.0;   // fraction of rows of C with only 1..3 nonzeros (cones, bounds)
};

// An r x c matrix of standard normal entries.
inline Eigen::MatrixXd gaussianMatrix(std::mt19937& rng, int r, int c) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::MatrixXd m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = gauss(rng);
  return m;
}

// A strictly convex QP with a known feasible point; g is large enough to make constraints bind.
inline Problem randomProblem(std::mt19937& rng, const RandomSpec& spec) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto randn = [&](int r, int c) { return gaussianMatrix(rng, r, c); };
  const int n = spec.n;
  Problem p;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(randn(n, n));
  const Eigen::MatrixXd q = qr.householderQ();
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) eig[i] = std::pow(10.0, spec.cond_log10 * unit(rng));
  p.H = q * eig.asDiagonal() * q.transpose();
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
  p.g = 10.0 * randn(n, 1);
  const Eigen::VectorXd xf = randn(n, 1);
  const int p_rows = spec.n_eq + (spec.redundant_eq && spec.n_eq >= 2 ? 1 : 0);
  p.A.resize(p_rows, n);
  if (spec.n_eq > 0) p.A.topRows(spec.n_eq) = randn(spec.n_eq, n);
  if (p_rows > spec.n_eq) p.A.row(p_rows - 1) = 2.0 * p.A.row(0) - 0.5 * p.A.row(1);
  p.b = p.A * xf;
  p.C = randn(spec.n_ineq, n);
  std::uniform_int_distribution<int> column(0, n - 1);
  for (int i = 0; i < spec.n_ineq; ++i) {
    if (!(unit(rng) < spec.sparse_rows)) continue;
    const Eigen::RowVectorXd full = p.C.row(i);
    p.C.row(i).setZero();
    const int keep = 1 + static_cast<int>(3 * unit(rng));
    for (int e = 0; e < keep; ++e) {
      const int j = column(rng);
      p.C(i, j) = full[j];
    }
  }
  const Eigen::VectorXd cx = p.C * xf;
  p.l.resize(spec.n_ineq);
  p.u.resize(spec.n_ineq);
  for (int i = 0; i < spec.n_ineq; ++i) {
    const double kind = unit(rng);
    const double lo = cx[i] - 3.0 * unit(rng), hi = cx[i] + 3.0 * unit(rng);
    if (unit(rng) < spec.equal_rows) {
      p.l[i] = p.u[i] = cx[i];
    } else if (kind < 0.3) {
      p.l[i] = lo;
      p.u[i] = kInf;
    } else if (kind < 0.6) {
      p.l[i] = -kInf;
      p.u[i] = hi;
    } else {
      p.l[i] = lo;
      p.u[i] = hi;
    }
  }
  if (spec.bounds) {
    p.x_lo.resize(n);
    p.x_hi.resize(n);
    for (int j = 0; j < n; ++j) {
      p.x_lo[j] = unit(rng) < 0.2 ? -kInf : xf[j] - 2.0 * unit(rng);
      p.x_hi[j] = unit(rng) < 0.2 ? kInf : xf[j] + 2.0 * unit(rng);
    }
  }
  return p;
}

struct Kkt {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
  double worst() const { return std::max({stationarity, primal, dual, complementarity}); }
};

// Scaled KKT residuals of (x, y, z) for the convention H x + g + A^T y + C^T z + z_b = 0.
inline Kkt kktResidual(const Problem& p, const Result& r) {
  Kkt k;
  const Eigen::VectorXd& x = r.x;
  const Eigen::VectorXd hx = p.H * x;
  Eigen::VectorXd grad = hx + p.g;
  double scale = 1.0 + std::max(hx.cwiseAbs().maxCoeff(), p.g.cwiseAbs().maxCoeff());
  if (p.nEq() > 0) {
    const Eigen::VectorXd ay = p.A.transpose() * r.y_eq;
    grad += ay;
    scale = std::max(scale, 1.0 + ay.cwiseAbs().maxCoeff());
    const Eigen::VectorXd res = p.A * x - p.b;
    for (int i = 0; i < p.nEq(); ++i) {
      const double s = 1.0 + std::abs(p.b[i]) + p.A.row(i).cwiseAbs().dot(x.cwiseAbs());
      k.primal = std::max(k.primal, std::abs(res[i]) / s);
    }
  }
  auto side = [&](double value, double lo, double hi, double z, double s) {
    const double viol = std::max({0.0, lo - value, value - hi});
    k.primal = std::max(k.primal, viol / s);
    if (z > 0.0) {
      if (hi == kInf)
        k.dual = std::max(k.dual, z);
      else
        k.complementarity = std::max(k.complementarity, z * std::abs(hi - value) / ((1 + z) * s));
    } else if (z < 0.0) {
      if (lo == -kInf)
        k.dual = std::max(k.dual, -z);
      else
        k.complementarity = std::max(k.complementarity, -z * std::abs(value - lo) / ((1 - z) * s));
    }
  };
  if (p.nIneq() > 0) {
    const Eigen::VectorXd cz = p.C.transpose() * r.z_ineq;
    grad += cz;
    scale = std::max(scale, 1.0 + cz.cwiseAbs().maxCoeff());
    const Eigen::VectorXd cx = p.C * x;
    for (int i = 0; i < p.nIneq(); ++i) {
      const double lo = p.l[i], hi = p.u[i];
      const double bnd =
          std::max(lo == -kInf ? 0.0 : std::abs(lo), hi == kInf ? 0.0 : std::abs(hi));
      const double s = 1.0 + bnd + p.C.row(i).cwiseAbs().dot(x.cwiseAbs());
      side(cx[i], lo, hi, r.z_ineq[i], s);
    }
  }
  if (p.hasBounds()) {
    grad += r.z_bound;
    scale = std::max(scale, 1.0 + r.z_bound.cwiseAbs().maxCoeff());
    for (int j = 0; j < p.n(); ++j) {
      const double lo = p.x_lo[j], hi = p.x_hi[j];
      const double bnd =
          std::max(lo == -kInf ? 0.0 : std::abs(lo), hi == kInf ? 0.0 : std::abs(hi));
      side(x[j], lo, hi, r.z_bound[j], 1.0 + bnd + std::abs(x[j]));
    }
  }
  k.stationarity = grad.cwiseAbs().maxCoeff() / scale;
  return k;
}

}  // namespace passid::qp::test
