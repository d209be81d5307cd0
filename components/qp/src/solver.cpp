// Dense convex QP solver: equality elimination, then Goldfarb-Idnani dual active set iterations.
#include "passid/qp/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Cholesky>

#include "passid/qp/validate.hpp"

namespace passid::qp {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPdTol = 1e-14;
// How far beyond feasibility_tol a row implied by the active rows or the equalities may be
// violated and still count as their rounding (README.md, "Degenerate problems").
constexpr double kImpliedTol = 1e3;

}  // namespace

void Solver::resize(int n, int n_eq, int n_ineq, bool bounds) {
  n_ = n;
  p_ = n_eq;
  mi_ = n_ineq;
  nb_ = bounds ? n : 0;
  const int nc = mi_ + nb_;
  eq_.resize(n, n_eq);
  rows_.resize(n_ineq, n);
  f_.resize(n);
  y_.resize(n);
  x_.resize(n);
  cx_.resize(n_ineq);
  np_.resize(n);
  s_act_.resize(n);
  dy_.resize(n);
  u_.resize(n + 1);
  v_.resize(n);
  hx_.resize(n);
  state_.resize(nc);
  aside_.setZero(nc);
  act_id_.resize(n);
  act_side_.resize(n);
  np_idx_.resize(n);
  bounded_.resize(nb_);
  bounded_count_ = 0;
  warm_ineq_.setZero(n_ineq);
  warm_bound_.setZero(nb_);
  result_.x.setZero(n);
  result_.y_eq.setZero(n_eq);
  result_.z_ineq.setZero(n_ineq);
  result_.z_bound.setZero(nb_);
  result_.active_ineq.setZero(n_ineq);
  result_.active_bound.setZero(nb_);
}

bool Solver::warmStart(const Eigen::VectorXi& active_ineq, const Eigen::VectorXi& active_bound) {
  if (active_ineq.size() != mi_ || active_bound.size() != nb_) return false;
  warm_ineq_ = active_ineq;
  warm_bound_ = active_bound;
  return true;
}

bool Solver::sizesMatch(const Problem& p) const {
  return p.n() == n_ && p.nEq() == p_ && p.nIneq() == mi_ && (p.hasBounds() ? n_ : 0) == nb_;
}

void Solver::normal(int id, int side, Eigen::VectorXd& out) {
  const int m = eq_.freeDim();
  np_nnz_ = -1;
  if (id < mi_) {
    rows_.reduce(id, eq_, out);
    int len = 0;
    if (const int* cols = rows_.sparseColumns(id, len); cols != nullptr && 4 * len <= m) {
      np_nnz_ = len;
      for (int e = 0; e < len; ++e) {
        const int s = eq_.freeIndex(cols[e]);
        if (s < 0) {
          np_nnz_ = -1;
          break;
        }
        np_idx_[e] = s;
      }
    }
  } else {
    eq_.reduceUnit(id - mi_, out);
    const int s = eq_.freeIndex(id - mi_);
    if (s >= 0) {
      np_idx_[0] = s;
      np_nnz_ = 1;
    }
  }
  if (side > 0) out.head(m) = -out.head(m);
}

double Solver::project(double& dnorm2, bool steps) {
  if (np_nnz_ >= 0) return f_.project(np_, dnorm2, steps, np_idx_.data(), np_nnz_);
  return f_.project(np_, dnorm2, steps);
}

double Solver::slack(int id, int side, const Problem& p) const {
  if (id < mi_) return side < 0 ? cx_[id] - p.l[id] : p.u[id] - cx_[id];
  const int j = id - mi_;
  return side < 0 ? x_[j] - p.x_lo[j] : p.x_hi[j] - x_[j];
}

void Solver::updatePrimal() {
  eq_.expand(y_, x_);
  if (mi_ > 0) rows_.multiply(x_, cx_);
}

int Solver::mostViolated(const Problem& p, int& side, double tol, Scan scan) const {
  int best = -1;
  double best_score = 0.0;
  auto consider = [&](int id, double value, double lo, double hi, double norm) {
    const double scale = norm > 0.0 ? norm : 1.0;
    if (value < lo) {
      const double viol = lo - value;
      const double score = viol / scale;
      if (viol > tol * (scale + std::abs(lo)) && score > best_score) {
        best = id;
        best_score = score;
        side = -1;
      }
    } else if (value > hi) {
      const double viol = value - hi;
      const double score = viol / scale;
      if (viol > tol * (scale + std::abs(hi)) && score > best_score) {
        best = id;
        best_score = score;
        side = +1;
      }
    }
  };
  auto row = [&](int i) {
    if (state_[i] == 0 && aside_[i] == 0) consider(i, cx_[i], p.l[i], p.u[i], rows_.norm(i));
  };
  if (scan == Scan::All) {
    for (int i = 0; i < mi_; ++i) row(i);
  } else if (mi_ == 0) {
    if (scan == Scan::Dense) return best;
  } else if (scan == Scan::Sparse) {
    const int* list = rows_.sparseRows();
    for (int k = 0; k < rows_.sparseCount(); ++k) row(list[k]);
  } else {
    const int* list = rows_.denseRows();
    for (int k = 0; k < rows_.denseCount(); ++k) row(list[k]);
    return best;
  }
  for (int e = 0; e < bounded_count_; ++e) {
    const int j = bounded_[e];
    if (state_[mi_ + j] != 0 || aside_[mi_ + j] != 0) continue;
    consider(mi_ + j, x_[j], p.x_lo[j], p.x_hi[j], 1.0);
  }
  return best;
}

bool Solver::impliedByEqualities(int id, const Eigen::Ref<const Eigen::VectorXd>& reduced,
                                 double dep2) const {
  const double row = id < mi_ ? rows_.norm(id) : 1.0;
  return !(reduced.squaredNorm() > dep2 * row * row);
}

bool Solver::withinRounding(int id, double violation, const Problem& p, const Settings& s) const {
  double scale = 1.0, bound = 0.0;
  if (id < mi_) {
    scale = rows_.norm(id) > 0.0 ? rows_.norm(id) : 1.0;
    bound = std::max(p.l[id] == -kInf ? 0.0 : std::abs(p.l[id]),
                     p.u[id] == kInf ? 0.0 : std::abs(p.u[id]));
  } else {
    const int j = id - mi_;
    bound = std::max(p.x_lo[j] == -kInf ? 0.0 : std::abs(p.x_lo[j]),
                     p.x_hi[j] == kInf ? 0.0 : std::abs(p.x_hi[j]));
  }
  return violation <= kImpliedTol * s.feasibility_tol * (scale + bound);
}

bool Solver::releaseViolatedAside(const Problem& p, const Settings& s) {
  bool released = false;
  const int nc = mi_ + nb_;
  for (int id = 0; id < nc; ++id) {
    if (aside_[id] == 0) continue;
    const double violation = std::max({0.0, -slack(id, -1, p), -slack(id, +1, p)});
    if (!withinRounding(id, violation, p, s)) {
      aside_[id] = 0;
      released = true;
    }
  }
  return released;
}

void Solver::dropActive(int k) {
  const int q = f_.active();
  state_[act_id_[k]] = 0;
  for (int j = k; j + 1 < q; ++j) {
    act_id_[j] = act_id_[j + 1];
    act_side_[j] = act_side_[j + 1];
    u_[j] = u_[j + 1];
    s_act_[j] = s_act_[j + 1];
  }
  f_.drop(k);
}

void Solver::seedWarmStart(const Problem& p, const Settings& s) {
  const int m = eq_.freeDim();
  const double dep2 = s.dependency_tol * s.dependency_tol;
  updatePrimal();  // slacks at the unconstrained minimiser
  const int nc = mi_ + nb_;
  for (int id = 0; id < nc && f_.active() < m; ++id) {
    const int side = id < mi_ ? warm_ineq_[id] : warm_bound_[id - mi_];
    if (side == 0) continue;
    const int sd = side > 0 ? 1 : -1;
    if (id < mi_ ? (sd < 0 ? p.l[id] == -kInf : p.u[id] == kInf)
                 : (sd < 0 ? p.x_lo[id - mi_] == -kInf : p.x_hi[id - mi_] == kInf))
      continue;
    normal(id, sd, np_);
    if (impliedByEqualities(id, np_.head(m), dep2)) continue;  // a combination of the equalities
    double dn2 = 0.0;
    const double z2 = project(dn2, false);
    if (!(z2 > dep2 * dn2)) continue;  // dependent on the seeds already taken
    const int q = f_.active();
    act_id_[q] = id;
    act_side_[q] = sd;
    s_act_[q] = slack(id, sd, p);
    state_[id] = sd;
    f_.add();
  }
  // Make the seeds tight; drop the one with the most negative multiplier until all are >= 0.
  while (f_.active() > 0) {
    f_.equalityStep(s_act_, dy_, u_);
    const int q = f_.active();
    Eigen::Index k = 0;
    if (u_.head(q).minCoeff(&k) >= 0.0) {
      y_.head(m) += dy_.head(m);
      break;
    }
    dropActive(static_cast<int>(k));
  }
  result_.warm_start_size = f_.active();
}

Status Solver::solve(const Problem& p, const Settings& s) {
  const Clock::time_point start = Clock::now();
  const Status check = validate(p);
  if (check == Status::BadInput) {
    result_.status = check;
    result_.iterations = 0;
    return check;
  }
  if (!sizesMatch(p)) resize(p.n(), p.nEq(), p.nIneq(), p.hasBounds());
  state_.setZero();
  aside_.setZero();
  result_.warm_start_size = 0;
  result_.equality_rank = 0;
  f_.initialise(eq_.reducedHessian(), 0, kPdTol);  // empty active set
  y_.setZero();
  if (check != Status::Optimal) return finish(p, s, check, 0, false);
  bounded_count_ = 0;  // the variables with a finite bound: the only ones the scans look at
  for (int j = 0; j < nb_; ++j)
    if (p.x_lo[j] != -kInf || p.x_hi[j] != kInf) bounded_[bounded_count_++] = j;
  if (!eq_.factor(p.A, p.b, s.rank_tol)) return finish(p, s, Status::Infeasible, 0, false);
  result_.equality_rank = eq_.rank();
  eq_.reduce(p.H, p.g, s.regularisation);
  const int m = eq_.freeDim();
  if (mi_ > 0) rows_.load(p.C);
  if (!f_.initialise(eq_.reducedHessian(), m, kPdTol))
    return finish(p, s, Status::NotConvex, 0, false);
  f_.unconstrainedMinimiser(eq_.reducedGradient(), y_);
  if (s.warm_start) seedWarmStart(p, s);

  const int nc = mi_ + nb_;
  const int max_iter = s.max_iterations > 0 ? s.max_iterations : 5 * (p_ + nc + n_) + 50;
  const double dep2 = s.dependency_tol * s.dependency_tol;
  const bool timed = s.time_limit_s > 0.0;
  int iterations = 0;
  for (;;) {
    // Lazy dense rows: the packed dense rows of C (torque limits, passivity: mostly inactive) are
    // evaluated only once the sparse rows and the bounds hold. Any violated constraint is a valid
    // GI choice; the solve ends only when every row and bound holds.
    eq_.expand(y_, x_);
    int side = 0;
    int pick = -1;
    if (mi_ > 0) rows_.multiplySparse(x_, cx_);
    pick = mostViolated(p, side, s.feasibility_tol, Scan::Sparse);
    if (pick < 0 && mi_ > 0) {
      rows_.multiplyDense(x_, cx_);
      pick = mostViolated(p, side, s.feasibility_tol, Scan::Dense);
    }
    if (pick < 0 && !releaseViolatedAside(p, s)) return finish(p, s, Status::Optimal, iterations);
    if (pick < 0) continue;  // a row set aside moved beyond its rounding: pick it again
    normal(pick, side, np_);
    double sp = slack(pick, side, p);  // < 0
    if (impliedByEqualities(pick, np_.head(m), dep2)) {
      // constant where the equalities hold: violated beyond their rounding, nothing satisfies it
      if (!withinRounding(pick, -sp, p, s)) return finish(p, s, Status::Infeasible, iterations);
      aside_[pick] = 1;
      continue;
    }
    double u_plus = 0.0;
    for (;;) {
      if (iterations >= max_iter) return finish(p, s, Status::IterationLimit, iterations);
      if (timed && std::chrono::duration<double>(Clock::now() - start).count() > s.time_limit_s)
        return finish(p, s, Status::TimeLimit, iterations);
      double dn2 = 0.0;
      const double z2 = project(dn2);
      const bool dependent = !(z2 > dep2 * dn2);
      const int q = f_.active();
      const Eigen::VectorXd& r = f_.r();
      double t1 = kInf;
      int block = -1;
      for (int j = 0; j < q; ++j) {
        if (r[j] > 0.0) {
          const double ratio = u_[j] / r[j];
          if (ratio < t1) {
            t1 = ratio;
            block = j;
          }
        }
      }
      const double t2 = dependent ? kInf : -sp / z2;
      if (block < 0 && dependent) {
        // The row is a combination of active rows that no drop can free. Violated by no more
        // than their rounding (a degenerate vertex) and before any partial step (so that the
        // iterate is still the minimiser on the active rows), it holds with them: set it aside.
        if (u_plus > 0.0 || !withinRounding(pick, -sp, p, s))
          return finish(p, s, Status::Infeasible, iterations);
        aside_[pick] = 1;
        break;
      }
      ++iterations;
      const double t = std::min(t1, t2);
      if (!dependent) {
        y_.head(m).noalias() += t * f_.z().head(m);
        sp += t * z2;
      }
      u_.head(q).noalias() -= t * r.head(q);
      u_plus += t;
      if (t2 <= t1) {
        act_id_[q] = pick;
        act_side_[q] = side;
        u_[q] = u_plus;
        state_[pick] = side;
        f_.add();
        break;
      }
      u_[block] = 0.0;
      dropActive(block);
    }
  }
}

Status Solver::finish(const Problem& p, const Settings& s, Status status, int iterations,
                      bool primal) {
  result_.status = status;
  result_.iterations = iterations;
  const int q = f_.active();
  if (!primal) {
    result_.x.setZero();
    result_.objective = 0.0;
    result_.y_eq.setZero();
    result_.z_ineq.setZero();
    result_.z_bound.setZero();
    result_.active_ineq.setZero();
    result_.active_bound.setZero();
    return status;
  }
  updatePrimal();
  result_.x = x_;
  hx_.noalias() = p.H.selfadjointView<Eigen::Lower>() * x_;
  result_.objective = 0.5 * x_.dot(hx_) + p.g.dot(x_);
  result_.z_ineq.setZero();
  result_.z_bound.setZero();
  for (int j = 0; j < q; ++j) {
    const double z = act_side_[j] * u_[j];
    const int id = act_id_[j];
    if (id < mi_)
      result_.z_ineq[id] = z;
    else
      result_.z_bound[id - mi_] = z;
  }
  result_.active_ineq = state_.head(mi_);
  result_.active_bound = state_.tail(nb_);
  // v = H x + g + C^T z + z_b; then A^T y = -v on the pivot columns.
  v_ = hx_ + s.regularisation * x_ + p.g;
  // C^T z over the active rows only (z is zero elsewhere).
  for (int j = 0; j < q; ++j) {
    const int id = act_id_[j];
    if (id < mi_) v_.noalias() += result_.z_ineq[id] * p.C.row(id).transpose();
  }
  if (nb_ > 0) v_ += result_.z_bound;
  if (p_ > 0) eq_.multipliers(v_, result_.y_eq);
  if (status == Status::Optimal) {
    warm_ineq_ = result_.active_ineq;
    warm_bound_ = result_.active_bound;
  }
  return status;
}

}  // namespace passid::qp
