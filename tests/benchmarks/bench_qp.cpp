// Benchmarks of passid_qp on a generator shaped like the whole-body controller's QP (JSON output).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "passid/qp/solver.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using passid::qp::kInf;
using passid::qp::Problem;
using passid::qp::Settings;
using passid::qp::Solver;
using passid::qp::Status;

// TALOS-like sizes: 6 base + 32 joints; 2 feet x 4 points + 1 hand x 4 points, 3D forces.
constexpr int kNv = 38, kJoints = 32, kPoints = 12, kNf = 3 * kPoints, kN = kNv + kNf;
constexpr int kContacts = 3, kNeq = 6 * kContacts + 6;
// Ring of successive control ticks; the state follows a periodic, smooth trajectory.
constexpr int kTicks = 200;

// Joint index ranges (after the 6 base coordinates) of the kinematic chains carrying contacts.
struct Chain {
  int first, count;
};
constexpr Chain kLeftLeg{6, 6}, kRightLeg{12, 6}, kTorso{18, 2}, kLeftArm{20, 7};

// A matrix that moves smoothly with the tick phase: X0 + a (sin(phi) X1 + cos(phi) X2) on the
// sparsity pattern of X0.
struct Smooth {
  MatrixXd x0, x1, x2;
  MatrixXd at(double phi, double amplitude) const {
    return x0 + amplitude * (std::sin(phi) * x1 + std::cos(phi) * x2);
  }
};

class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {
    // Mass matrix M = B^T B, B = (I + E) S: 90 kg base, ~10 kg m^2 base inertia, lighter
    // distal joints, 15 % random coupling.
    VectorXd col_scale(kNv);
    for (int i = 0; i < kNv; ++i)
      col_scale[i] = i < 3 ? std::sqrt(90.0) : i < 6 ? std::sqrt(10.0) : 1.3 - 0.03 * (i - 6);
    mass_b_ = smooth(kNv, kNv, [&](int, int c) { return 0.15 * col_scale[c] / std::sqrt(kNv); });
    mass_b_.x0 += col_scale.asDiagonal().toDenseMatrix();
    // Contact Jacobians (6 rows each): base columns dense, chain columns dense, others zero.
    jc_ = smooth(6 * kContacts, kNv, [&](int r, int c) {
      const int contact = r / 6;
      if (c < 6) return 1.0;
      const Chain chain = contact == 0 ? kLeftLeg : contact == 1 ? kRightLeg : kLeftArm;
      const bool in_chain = c >= chain.first && c < chain.first + chain.count;
      const bool torso = contact == 2 && c >= kTorso.first && c < kTorso.first + kTorso.count;
      return in_chain || torso ? (r % 6 < 3 ? 0.25 : 0.6) : 0.0;
    });
    // Base columns of a contact Jacobian are rigid-body: [I -[p]x; 0 I] for the contact at p.
    const Eigen::Vector3d where[kContacts] = {{0.0, 0.1, -1.0}, {0.0, -0.1, -1.0}, {0.5, 0.3, 0.3}};
    for (int c = 0; c < kContacts; ++c) {
      Eigen::Matrix<double, 6, 6> base = Eigen::Matrix<double, 6, 6>::Identity();
      const Eigen::Vector3d& q = where[c];
      base.topRightCorner<3, 3>() << 0, q.z(), -q.y(), -q.z(), 0, q.x(), q.y(), -q.x(), 0;
      jc_.x0.block<6, 6>(6 * c, 0) = base;
      jc_.x1.block<6, 6>(6 * c, 0) *= 0.05;
      jc_.x2.block<6, 6>(6 * c, 0) *= 0.05;
    }
    jdot_qd_ = smooth(6 * kContacts, 1, [](int, int) { return 0.3; });
    bias_ = smooth(kNv, 1, [](int, int) { return 4.0; });
    bias_.x0(2, 0) = 90.0 * 9.81;  // gravity on the base
    // Contact-point offsets in each contact frame (foot sole 0.2 x 0.1 m, hand pad 0.06 m).
    grasp_ = MatrixXd::Zero(6 * kContacts, kNf);
    for (int c = 0; c < kContacts; ++c) {
      const double hx = c < 2 ? 0.1 : 0.03, hy = c < 2 ? 0.05 : 0.03;
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d p((k & 1 ? hx : -hx), (k & 2 ? hy : -hy), 0.0);
        const int col = 3 * (4 * c + k);
        grasp_.block<3, 3>(6 * c, col).setIdentity();
        Eigen::Matrix3d skew;
        skew << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
        grasp_.block<3, 3>(6 * c + 3, col) = skew;
      }
    }
    // Tasks on accelerations: CoM (3), waist orientation (3), angular momentum (3), posture (32).
    com_ = smooth(3, kNv, [](int, int c) { return c < 18 ? 0.5 : 0.1; });
    angmom_ = smooth(3, kNv, [](int, int) { return 1.0; });
    com_ref_ = smooth(3, 1, [](int, int) { return 0.3; });
    waist_ref_ = smooth(3, 1, [](int, int) { return 1.0; });
    posture_ref_ = smooth(kJoints, 1, [](int, int) { return 5.0; });
    hand_force_ref_ = smooth(3, 1, [](int, int) { return 5.0; });
    hand_force_ref_.x0(0, 0) = 40.0;  // push on the wall along the hand normal
    passivity_row_ = smooth(1, kN, [](int, int) { return 1.0; });
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    tau_max_.resize(kJoints);
    qdd_lo_.resize(kJoints);
    qdd_hi_.resize(kJoints);
    for (int j = 0; j < kJoints; ++j) {
      tau_max_[j] = j < 12 ? 100.0 + 150.0 * unit(rng_) : 30.0 + 30.0 * unit(rng_);
      qdd_lo_[j] = -(4.0 + 26.0 * unit(rng_));
      qdd_hi_[j] = 4.0 + 26.0 * unit(rng_);
    }
  }

  Problem tick(int k) const {
    const double phi = 2.0 * M_PI * k / kTicks;
    const double a = 0.03;
    const MatrixXd b = mass_b_.at(phi, a);
    MatrixXd m = b.transpose() * b;
    m.diagonal().array() += 0.05;
    const MatrixXd jc = jc_.at(phi, a);
    const MatrixXd jtg = jc.transpose() * grasp_;  // 38 x 36: generalised force of the points
    const VectorXd h = bias_.at(phi, a);
    Problem p;
    // Equalities: [J_c 0] x = -Jdot qd (contacts do not accelerate), [M_u -(J_c^T G)_u] x = -h_u.
    p.A = MatrixXd::Zero(kNeq, kN);
    p.A.topLeftCorner(6 * kContacts, kNv) = jc;
    p.A.bottomLeftCorner(6, kNv) = m.topRows(6);
    p.A.bottomRightCorner(6, kNf) = -jtg.topRows(6);
    p.b.resize(kNeq);
    p.b.head(6 * kContacts) = -jdot_qd_.at(phi, a);
    p.b.tail(6) = -h.head(6);
    // Cost: stacked weighted task rows W x ~ r, plus a small force regularisation.
    MatrixXd w = MatrixXd::Zero(3 + 3 + 3 + kJoints + 3 + kNf, kN);
    VectorXd r = VectorXd::Zero(w.rows());
    int row = 0;
    auto task = [&](const MatrixXd& jac, int col, const VectorXd& ref, double weight) {
      w.block(row, col, jac.rows(), jac.cols()) = std::sqrt(weight) * jac;
      r.segment(row, ref.size()) = std::sqrt(weight) * ref;
      row += static_cast<int>(jac.rows());
    };
    task(com_.at(phi, a), 0, com_ref_.at(phi, a), 10.0);
    task(MatrixXd::Identity(3, 3), 3, waist_ref_.at(phi, a), 1.0);
    task(angmom_.at(phi, a), 0, VectorXd::Zero(3), 0.01);
    task(MatrixXd::Identity(kJoints, kJoints), 6, posture_ref_.at(phi, a), 0.1);
    MatrixXd hand_sum(3, 12);
    hand_sum << MatrixXd::Identity(3, 3), MatrixXd::Identity(3, 3), MatrixXd::Identity(3, 3),
        MatrixXd::Identity(3, 3);
    task(hand_sum, kNv + 24, hand_force_ref_.at(phi, a), 1.0);
    task(MatrixXd::Identity(kNf, kNf), kNv, VectorXd::Zero(kNf), 1e-5);
    p.H = w.transpose() * w;
    p.g = -w.transpose() * r;
    // Inequalities (130 rows): torques 32, friction faces 48, normal forces 12, joint
    // accelerations 32, passivity 1, hand wrench safety 5.
    p.C = MatrixXd::Zero(130, kN);
    p.l.resize(130);
    p.u.resize(130);
    row = 0;
    for (int j = 0; j < kJoints; ++j, ++row) {  // tau = M_a qdd + h_a - (J^T G)_a f
      p.C.row(row).head(kNv) = m.row(6 + j);
      p.C.row(row).tail(kNf) = -jtg.row(6 + j);
      p.l[row] = -tau_max_[j] - h[6 + j];
      p.u[row] = tau_max_[j] - h[6 + j];
    }
    const double mu = 0.5;
    for (int pt = 0; pt < kPoints; ++pt) {
      // Feet push along +z; the hand pushes along +x of the world (a wall).
      const int nrm = pt < 8 ? 2 : 0, t1 = pt < 8 ? 0 : 1, t2 = pt < 8 ? 1 : 2;
      const int base = kNv + 3 * pt;
      for (int face = 0; face < 4; ++face, ++row) {
        p.C(row, base + (face < 2 ? t1 : t2)) = face % 2 ? -1.0 : 1.0;
        p.C(row, base + nrm) = -mu;
        p.l[row] = -kInf;
        p.u[row] = 0.0;
      }
    }
    for (int pt = 0; pt < kPoints; ++pt, ++row) {
      p.C(row, kNv + 3 * pt + (pt < 8 ? 2 : 0)) = 1.0;
      p.l[row] = pt < 8 ? 5.0 : 0.0;
      p.u[row] = pt < 8 ? 600.0 : 40.0;
    }
    for (int j = 0; j < kJoints; ++j, ++row) {
      p.C(row, 6 + j) = 1.0;
      p.l[row] = qdd_lo_[j];
      p.u[row] = qdd_hi_[j];
    }
    p.C.row(row) = passivity_row_.at(phi, a).row(0);
    p.l[row] = -kInf;
    p.u[row] = 50.0;
    ++row;
    for (int axis = 0; axis < 3; ++axis, ++row) {  // hand force sum within +-35 N per axis
      for (int k = 0; k < 4; ++k) p.C(row, kNv + 24 + 3 * k + axis) = 1.0;
      p.l[row] = -35.0;
      p.u[row] = 35.0;
    }
    for (int axis = 0; axis < 2; ++axis, ++row) {  // hand torque about the pad centre limited
      for (int k = 0; k < 4; ++k) {
        const double lever = (axis == 0 ? (k & 1) : (k & 2)) ? 0.03 : -0.03;
        p.C(row, kNv + 24 + 3 * k) = lever;
      }
      p.l[row] = -0.5;
      p.u[row] = 0.5;
    }
    return p;
  }

 private:
  template <class Pattern>
  Smooth smooth(int rows, int cols, Pattern scale) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    Smooth s{MatrixXd(rows, cols), MatrixXd(rows, cols), MatrixXd(rows, cols)};
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r) {
        const double sc = scale(r, c);
        s.x0(r, c) = sc * gauss(rng_);
        s.x1(r, c) = sc * gauss(rng_);
        s.x2(r, c) = sc * gauss(rng_);
      }
    return s;
  }

  std::mt19937 rng_;
  Smooth mass_b_, jc_, jdot_qd_, bias_, com_, angmom_, com_ref_, waist_ref_, posture_ref_,
      hand_force_ref_, passivity_row_;
  MatrixXd grasp_;
  VectorXd tau_max_, qdd_lo_, qdd_hi_;
};

const std::vector<Problem>& controllerTicks() {
  static const std::vector<Problem> ticks = [] {
    Generator gen(7);
    std::vector<Problem> out;
    out.reserve(kTicks);
    for (int k = 0; k < kTicks; ++k) out.push_back(gen.tick(k));
    return out;
  }();
  return ticks;
}

// Same-size copy: no allocation, every byte written (as the QP builder would).
void copyInto(const Problem& from, Problem& to) {
  to.H = from.H;
  to.g = from.g;
  to.A = from.A;
  to.b = from.b;
  to.C = from.C;
  to.l = from.l;
  to.u = from.u;
  to.x_lo = from.x_lo;
  to.x_hi = from.x_hi;
}

void runController(benchmark::State& state, bool warm) {
  const std::vector<Problem>& ticks = controllerTicks();
  Solver solver(kN, kNeq, 130, false);
  Settings settings;
  settings.warm_start = warm;
  // One pass over the ring first, so that the warm start of tick 0 comes from tick kTicks-1;
  // every solution of that pass must match an independent cold solve.
  Solver reference(kN, kNeq, 130, false);
  for (const Problem& p : ticks) {
    solver.solve(p, settings);
    reference.solve(p);
    const double gap = (solver.result().x - reference.result().x).cwiseAbs().maxCoeff();
    if (gap > 1e-8 * (1.0 + reference.result().x.cwiseAbs().maxCoeff())) {
      state.SkipWithError("warm and cold solutions differ");
      return;
    }
  }
  std::size_t k = 0;
  double active = 0.0, iterations = 0.0, solves = 0.0, no_dual_step = 0.0;
  // The controller's QP builder writes the matrices right before each solve, so the data is
  // cache-resident then; copying the tick into the live problem (untimed) reproduces that.
  Problem live = ticks[0];
  for (auto _ : state) {
    state.PauseTiming();
    copyInto(ticks[k], live);
    state.ResumeTiming();
    const Status status = solver.solve(live, settings);
    if (status != Status::Optimal) {
      state.SkipWithError(passid::qp::to_string(status));
      break;
    }
    const auto& r = solver.result();
    active += static_cast<double>((r.active_ineq.array() != 0).count());
    iterations += r.iterations + r.warm_start_size;
    no_dual_step += r.iterations == 0 ? 1.0 : 0.0;
    solves += 1.0;
    k = (k + 1) % ticks.size();
  }
  state.counters["active"] = active / std::max(solves, 1.0);
  state.counters["changes"] = iterations / std::max(solves, 1.0);
  // Share of solves where the seeded active set was already optimal (no dual iteration).
  state.counters["seed_optimal"] = no_dual_step / std::max(solves, 1.0);
}

void BM_QpControllerCold(benchmark::State& state) {
  runController(state, false);
}
void BM_QpControllerWarm(benchmark::State& state) {
  runController(state, true);
}

BENCHMARK(BM_QpControllerCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpControllerWarm)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
