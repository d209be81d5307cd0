// Motion tasks on TALOS: zero residual at the reference, J and drift against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/wbc/tasks.hpp"
#include "test_support.hpp"

namespace passid::wbc {
namespace {

using dynamics::Vector3;
using dynamics::Vector6;
using testing::halfSitting;
using testing::talos;

/// The outputs of one compute() call.
struct Rows {
  Eigen::MatrixXd J;
  Eigen::VectorXd drift, e, e_dot, xd_ref, xdd_ref;
  explicit Rows(const MotionTask& task, int nv)
      : J(Eigen::MatrixXd::Constant(task.dim(), nv, std::nan(""))),
        drift(Eigen::VectorXd::Constant(task.dim(), std::nan(""))),
        e(drift),
        e_dot(drift),
        xd_ref(drift),
        xdd_ref(drift) {}
  /// The task law o = xddot* - Jdot v - Kp e - Kd edot (eq. 4).
  Eigen::VectorXd law(const MotionTask& task) const {
    return xdd_ref - drift - task.kp().cwiseProduct(e) - task.kd().cwiseProduct(e_dot);
  }
};

/// A state near half-sitting with a non-trivial base pose, joint offsets and velocity.
struct State {
  Eigen::VectorXd q, v;
};

State randomState(unsigned seed) {
  const dynamics::Model& m = talos();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  const Eigen::VectorXd q0 = halfSitting();
  Eigen::VectorXd dq(m.nv);
  for (int i = 0; i < m.nv; ++i) dq[i] = 0.2 * u(rng);
  s.q = Eigen::VectorXd(m.nq);
  dynamics::integrate(m, q0, dq, 1.0, s.q);
  s.v = Eigen::VectorXd(m.nv);
  for (int i = 0; i < m.nv; ++i) s.v[i] = 0.6 * u(rng);
  return s;
}

class TasksTest : public ::testing::Test {
 protected:
  const dynamics::Model& m = talos();
  dynamics::Data data{m};

  Rows compute(MotionTask& task, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    dynamics::computeCycleTerms(m, data, q, v);
    Rows r(task, m.nv);
    task.compute(m, data, q, v, MotionRows{r.J, r.drift, r.e, r.e_dot, r.xd_ref, r.xdd_ref});
    EXPECT_TRUE(r.J.allFinite() && r.drift.allFinite() && r.e.allFinite() && r.e_dot.allFinite() &&
                r.xd_ref.allFinite() && r.xdd_ref.allFinite())
        << "task '" << task.name() << "' left rows unwritten";
    return r;
  }

  /// q(t) = q (+) v t: constant generalized velocity v, zero acceleration.
  Eigen::VectorXd along(const State& s, double t) const {
    Eigen::VectorXd qt(m.nq);
    dynamics::integrate(m, s.q, s.v, t, qt);
    return qt;
  }

  /// Checks J v = x'(0) and drift = x''(0) for x(t) a task quantity along q (+) v t (a = 0).
  void checkAgainstFiniteDifferences(MotionTask& task, const State& s,
                                     const std::function<Eigen::VectorXd(double)>& x, double tol) {
    const Rows r = compute(task, s.q, s.v);
    const double h1 = 1e-6, h2 = 1e-4;
    const Eigen::VectorXd x0 = x(0.0);
    const Eigen::VectorXd first = (x(h1) - x(-h1)) / (2.0 * h1);
    const Eigen::VectorXd second = (x(h2) - 2.0 * x0 + x(-h2)) / (h2 * h2);
    const Eigen::VectorXd jv = r.J * s.v;
    EXPECT_LT((jv - first).norm(), tol * (1.0 + first.norm()))
        << task.name() << "\nJ v   " << jv.transpose() << "\nFD    " << first.transpose();
    EXPECT_LT((r.drift - second).norm(), tol * (1.0 + second.norm()))
        << task.name() << "\ndrift " << r.drift.transpose() << "\nFD    " << second.transpose();
  }
};

constexpr double kFdTol = 1e-6;

// ---- SE(3) ----

TEST_F(TasksTest, Se3ZeroResidualAtTheReference) {
  const State s = randomState(1);
  for (const char* frame : {"left_sole_link", "base_link", "left_tool_tip_link", "head_2_link"}) {
    SE3Task task(frame, m, m.requireFrame(frame));
    task.setGains(Eigen::VectorXd::Constant(6, 50.0), Eigen::VectorXd::Constant(6, 7.0));
    dynamics::computeCycleTerms(m, data, s.q, s.v);
    const dynamics::SE3 placement = data.oMf[task.frame()];
    const Vector6 vel =
        dynamics::frameVelocity(m, data, task.frame(), dynamics::ReferenceFrame::LocalWorldAligned)
            .toVector();
    const Vector6 acc = (Vector6() << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6).finished();
    task.setReference(placement, vel, acc);
    const Rows r = compute(task, s.q, s.v);
    EXPECT_LT(r.e.norm(), 1e-12) << frame;
    EXPECT_LT(r.e_dot.norm(), 1e-12) << frame;
    EXPECT_LT((r.xd_ref - vel).norm(), 1e-15) << frame;
    EXPECT_LT((r.xdd_ref - acc).norm(), 1e-15) << frame;
    EXPECT_LT((r.law(task) - (acc - r.drift)).norm(), 1e-10) << frame;
  }
}

TEST_F(TasksTest, Se3ErrorIsPositionAndWorldRotationVector) {
  const State s = randomState(2);
  SE3Task task("hand", m, m.requireFrame("left_tool_tip_link"));
  dynamics::computeCycleTerms(m, data, s.q, s.v);
  const dynamics::SE3 M = data.oMf[task.frame()];
  const Vector3 dp(0.01, -0.02, 0.03), dr(0.05, 0.1, -0.07);
  // x* = exp(-dr) R, p - dp  =>  e = [dp; log3(R R*^T)] = [dp; dr].
  dynamics::SE3 ref;
  ref.p = M.p - dp;
  ref.R = Eigen::AngleAxisd(dr.norm(), -dr.normalized()).toRotationMatrix() * M.R;
  task.setReference(ref);
  const Rows r = compute(task, s.q, s.v);
  EXPECT_LT((r.e.head<3>() - dp).norm(), 1e-14);
  EXPECT_LT((r.e.tail<3>() - dr).norm(), 1e-12);
  // No reference velocity: edot is the frame's world-aligned twist = J v.
  EXPECT_LT((r.e_dot - r.J * s.v).norm(), 1e-12);
  // The law pulls back towards the reference.
  task.setGains(Eigen::VectorXd::Constant(6, 10.0), Eigen::VectorXd::Zero(6));
  const Rows r2 = compute(task, s.q, s.v);
  EXPECT_LT((r2.law(task) - (r2.xdd_ref - r2.drift - 10.0 * r2.e)).norm(), 1e-12);
}

TEST_F(TasksTest, Se3JacobianAndDriftMatchFiniteDifferences) {
  for (unsigned seed : {3u, 4u}) {
    const State s = randomState(seed);
    for (const char* frame : {"left_sole_link", "right_sole_link", "base_link",
                              "left_tool_tip_link", "arm_right_7_link"}) {
      SE3Task task(frame, m, m.requireFrame(frame));
      dynamics::Data d(m);
      dynamics::forwardKinematics(m, d, s.q);
      const dynamics::Matrix3 R0 = dynamics::framePlacement(m, d, task.frame()).R;
      // x(t) = [p(t); log3(R(t) R(0)^T)]: its rates at 0 are the world velocity and the world
      // angular velocity, its second derivatives the classical accelerations (w x w = 0).
      auto x = [&](double t) {
        dynamics::forwardKinematics(m, d, along(s, t));
        const dynamics::SE3 M = dynamics::framePlacement(m, d, task.frame());
        Eigen::VectorXd out(6);
        out << M.p, dynamics::log3(M.R * R0.transpose());
        return out;
      };
      checkAgainstFiniteDifferences(task, s, x, kFdTol);
    }
  }
}

TEST_F(TasksTest, Se3MaskKeepsTheSelectedRows) {
  const State s = randomState(5);
  SE3Task full("f", m, m.requireFrame("left_tool_tip_link"));
  SE3Task masked("m", m, m.requireFrame("left_tool_tip_link"));
  const Eigen::VectorXd kp = (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished();
  const Eigen::VectorXd kd = (Eigen::VectorXd(6) << 11, 12, 13, 14, 15, 16).finished();
  dynamics::computeCycleTerms(m, data, s.q, s.v);
  dynamics::SE3 ref = data.oMf[full.frame()];
  ref.p += Vector3(0.1, 0.2, 0.3);
  const Vector6 vel = Vector6::LinSpaced(0.1, 0.6), acc = Vector6::LinSpaced(-1.0, 1.0);
  for (SE3Task* t : {&full, &masked}) {
    t->setGains(kp, kd);
    t->setReference(ref, vel, acc);
  }
  for (const Eigen::VectorXi& mask : {(Eigen::VectorXi(6) << 0, 0, 0, 1, 1, 1).finished(),
                                      (Eigen::VectorXi(6) << 1, 0, 1, 0, 0, 1).finished(),
                                      (Eigen::VectorXi(6) << 0, 1, 0, 0, 0, 0).finished()}) {
    masked.setMask(mask);
    std::vector<int> kept;
    for (int i = 0; i < 6; ++i)
      if (mask[i]) kept.push_back(i);
    ASSERT_EQ(masked.dim(), static_cast<int>(kept.size()));
    EXPECT_EQ(masked.fullDim(), 6);
    const Rows a = compute(full, s.q, s.v), b = compute(masked, s.q, s.v);
    for (int k = 0; k < masked.dim(); ++k) {
      const int i = kept[k];
      EXPECT_EQ(b.J.row(k), a.J.row(i)) << "row " << i;
      EXPECT_EQ(b.drift[k], a.drift[i]);
      EXPECT_EQ(b.e[k], a.e[i]);
      EXPECT_EQ(b.e_dot[k], a.e_dot[i]);
      EXPECT_EQ(b.xd_ref[k], a.xd_ref[i]);
      EXPECT_EQ(b.xdd_ref[k], a.xdd_ref[i]);
      EXPECT_EQ(masked.kp()[k], kp[i]);
      EXPECT_EQ(masked.kd()[k], kd[i]);
    }
    EXPECT_EQ(masked.kpFull(), kp);
    EXPECT_EQ(masked.kdFull(), kd);
  }
  // Gains set after the mask follow it too.
  masked.setMask((Eigen::VectorXi(6) << 0, 0, 0, 1, 1, 1).finished());
  masked.setGains(2.0 * kp, 2.0 * kd);
  EXPECT_EQ(masked.kp(), (2.0 * kp).tail(3));
  EXPECT_EQ(masked.kd(), (2.0 * kd).tail(3));
}

// ---- CoM ----

TEST_F(TasksTest, ComZeroResidualAtTheReference) {
  const State s = randomState(6);
  ComTask task;
  task.setGains(Eigen::VectorXd::Constant(3, 50.0), Eigen::VectorXd::Constant(3, 5.0));
  dynamics::computeCycleTerms(m, data, s.q, s.v);
  const Vector3 acc(0.3, -0.1, 0.2);
  task.setReference(data.com, data.vcom, acc);
  const Rows r = compute(task, s.q, s.v);
  EXPECT_LT(r.e.norm(), 1e-14);
  EXPECT_LT(r.e_dot.norm(), 1e-14);
  EXPECT_LT((r.xdd_ref - acc).norm(), 1e-15);
  EXPECT_LT((r.law(task) - (acc - r.drift)).norm(), 1e-12);
  EXPECT_GT(r.drift.norm(), 1e-3);  // a real drift at this velocity, so the check means something
  // Off the reference the error is c - c*.
  task.setReference(data.com - Vector3(0.0, 0.0, 0.02));
  const Rows r2 = compute(task, s.q, s.v);
  EXPECT_LT((r2.e - Vector3(0.0, 0.0, 0.02)).norm(), 1e-14);
  EXPECT_LT((r2.e_dot - r2.J * s.v).norm(), 1e-12);
}

TEST_F(TasksTest, ComJacobianAndDriftMatchFiniteDifferences) {
  for (unsigned seed : {7u, 8u}) {
    const State s = randomState(seed);
    ComTask task;
    dynamics::Data d(m);
    auto x = [&](double t) {
      dynamics::computeCycleTerms(m, d, along(s, t), s.v);
      return Eigen::VectorXd(d.com);
    };
    checkAgainstFiniteDifferences(task, s, x, kFdTol);
  }
}

TEST_F(TasksTest, ComMaskKeepsTheSelectedRows) {
  const State s = randomState(9);
  ComTask full, masked;
  masked.setMask((Eigen::VectorXi(3) << 1, 1, 0).finished());
  ASSERT_EQ(masked.dim(), 2);
  const Rows a = compute(full, s.q, s.v), b = compute(masked, s.q, s.v);
  EXPECT_EQ(b.J, a.J.topRows(2));
  EXPECT_EQ(b.drift, a.drift.head(2));
  EXPECT_EQ(b.e, a.e.head(2));
}

// ---- Posture ----

TEST_F(TasksTest, PostureZeroResidualAtTheReference) {
  const State s = randomState(10);
  PostureTask task("posture", m);
  ASSERT_EQ(task.fullDim(), m.nj);
  task.setGains(Eigen::VectorXd::Constant(m.nj, 80.0), Eigen::VectorXd::Constant(m.nj, 17.9));
  const Eigen::VectorXd acc = Eigen::VectorXd::LinSpaced(m.nj, -1.0, 1.0);
  task.setReference(s.q.tail(m.nj), s.v.tail(m.nj), acc);
  const Rows r = compute(task, s.q, s.v);
  EXPECT_LT(r.e.norm(), 1e-15);
  EXPECT_LT(r.e_dot.norm(), 1e-15);
  EXPECT_EQ(r.xd_ref, s.v.tail(m.nj));
  EXPECT_EQ(r.xdd_ref, acc);
  EXPECT_LT((r.law(task) - acc).norm(), 1e-15);  // no drift: o = qddot_j*
  // Position only: xdot* = 0, so edot = qdot_j.
  task.setReference(s.q.tail(m.nj));
  const Rows moving = compute(task, s.q, s.v);
  EXPECT_LT(moving.e.norm(), 1e-15);
  EXPECT_LT((moving.e_dot - s.v.tail(m.nj)).norm(), 1e-15);
  EXPECT_EQ(moving.xd_ref.norm(), 0.0);
  EXPECT_EQ(moving.xdd_ref.norm(), 0.0);
  // Off the reference: e = q_j - q_j*.
  Eigen::VectorXd ref = s.q.tail(m.nj);
  ref[3] -= 0.1;
  task.setReference(ref);
  Eigen::VectorXd v_rest = s.v;
  v_rest.tail(m.nj).setZero();
  const Rows off = compute(task, s.q, v_rest);
  EXPECT_NEAR(off.e[3], 0.1, 1e-15);
  EXPECT_NEAR(off.law(task)[3], -8.0, 1e-12);
}

TEST_F(TasksTest, PostureReferenceRejectsWrongSizes) {
  PostureTask task("posture", m);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nj);
  EXPECT_THROW(task.setReference(Eigen::VectorXd::Zero(m.nj - 1)), std::invalid_argument);
  EXPECT_THROW(task.setReference(Eigen::VectorXd::Zero(m.nq)), std::invalid_argument);
  EXPECT_THROW(task.setReference(q, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(task.setReference(q, q, Eigen::VectorXd::Zero(m.nv)), std::invalid_argument);
  Eigen::VectorXd bad = q;
  bad[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(task.setReference(bad), std::invalid_argument);
  EXPECT_NO_THROW(task.setReference(q, q, q));
}

TEST_F(TasksTest, PostureJacobianAndDriftMatchFiniteDifferences) {
  const State s = randomState(11);
  PostureTask task("posture", m);
  checkAgainstFiniteDifferences(
      task, s, [&](double t) { return Eigen::VectorXd(along(s, t).tail(m.nj)); }, kFdTol);
  const Rows r = compute(task, s.q, s.v);
  EXPECT_EQ(r.J.leftCols(6).norm(), 0.0);
  EXPECT_EQ(r.J.rightCols(m.nj), Eigen::MatrixXd::Identity(m.nj, m.nj));
  EXPECT_EQ(r.drift.norm(), 0.0);
}

TEST_F(TasksTest, PostureMaskKeepsTheSelectedJoints) {
  const State s = randomState(12);
  PostureTask task("posture", m);
  Eigen::VectorXi mask = Eigen::VectorXi::Zero(m.nj);
  const int joints[] = {0, 5, 13, m.nj - 1};
  for (int j : joints) mask[j] = 1;
  Eigen::VectorXd kp(m.nj);
  for (int j = 0; j < m.nj; ++j) kp[j] = 1.0 + j;
  task.setGains(kp, 2.0 * kp);
  task.setMask(mask);
  Eigen::VectorXd ref = Eigen::VectorXd::Zero(m.nj);
  task.setReference(ref);
  ASSERT_EQ(task.dim(), 4);
  const Rows r = compute(task, s.q, s.v);
  for (int k = 0; k < 4; ++k) {
    const int j = joints[k];
    EXPECT_EQ(r.J(k, 6 + j), 1.0);
    EXPECT_EQ(r.J.row(k).sum(), 1.0);
    EXPECT_EQ(r.e[k], s.q[7 + j]);
    EXPECT_EQ(r.e_dot[k], s.v[6 + j]);
    EXPECT_EQ(task.kp()[k], kp[j]);
    EXPECT_EQ(task.kd()[k], 2.0 * kp[j]);
  }
}

// ---- Angular momentum ----

TEST_F(TasksTest, AngularMomentumZeroResidualAtTheReference) {
  const State s = randomState(13);
  AngularMomentumTask task;
  task.setGain(10.0);
  EXPECT_EQ(task.kp(), Eigen::VectorXd::Zero(3));
  EXPECT_EQ(task.kd(), Eigen::VectorXd::Constant(3, 10.0));
  dynamics::computeCycleTerms(m, data, s.q, s.v);
  const Vector3 k = data.hg.tail<3>(), k_dot(0.5, -0.5, 1.0);
  ASSERT_GT(k.norm(), 1e-2);
  task.setReference(k, k_dot);
  const Rows r = compute(task, s.q, s.v);
  EXPECT_EQ(r.e.norm(), 0.0);
  EXPECT_LT(r.e_dot.norm(), 1e-14);
  EXPECT_LT((r.xd_ref - k).norm(), 1e-15);
  EXPECT_LT((r.xdd_ref - k_dot).norm(), 1e-15);
  EXPECT_LT((r.law(task) - (k_dot - r.drift)).norm(), 1e-12);
  // Eq. 5: o = kdot* - dAg v + Kp (k* - k); with k* = 0 the law damps the momentum.
  task.setReference();
  const Rows r0 = compute(task, s.q, s.v);
  EXPECT_LT((r0.law(task) - (-r0.drift - 10.0 * k)).norm(), 1e-12);
}

TEST_F(TasksTest, AngularMomentumJacobianAndDriftMatchFiniteDifferences) {
  for (unsigned seed : {14u, 15u}) {
    const State s = randomState(seed);
    AngularMomentumTask task;
    dynamics::Data d(m);
    // k(t) = Ag(q(t)) v with v constant: k(t) - k(0) has rate Ag a + dAg v = dAg v; J v = k.
    const Rows r = compute(task, s.q, s.v);
    dynamics::computeCycleTerms(m, d, s.q, s.v);
    EXPECT_LT((r.J * s.v - d.hg.tail<3>()).norm(), 1e-12);
    const double h = 1e-6;
    auto k = [&](double t) {
      dynamics::computeCycleTerms(m, d, along(s, t), s.v);
      return Vector3(d.hg.tail<3>());
    };
    const Vector3 rate = (k(h) - k(-h)) / (2.0 * h);
    EXPECT_LT((r.drift - rate).norm(), kFdTol * (1.0 + rate.norm()))
        << "drift " << r.drift.transpose() << "\nFD    " << rate.transpose();
    EXPECT_GT(rate.norm(), 1e-3);
  }
}

// ---- Gains and masks ----

TEST(MotionTaskGains, SetGainsRejectsNegativeNonFiniteAndWrongSize) {
  ComTask task;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd ok = Eigen::VectorXd::Constant(3, 5.0);
  for (double bad : {-1.0, -1e-12, nan, inf, -inf}) {
    Eigen::VectorXd g = ok;
    g[1] = bad;
    EXPECT_THROW(task.setGains(g, ok), std::invalid_argument) << "kp " << bad;
    EXPECT_THROW(task.setGains(ok, g), std::invalid_argument) << "kd " << bad;
  }
  EXPECT_THROW(task.setGains(Eigen::VectorXd::Ones(2), ok), std::invalid_argument);
  EXPECT_THROW(task.setGains(ok, Eigen::VectorXd::Ones(4)), std::invalid_argument);
  // A rejected call leaves the previous gains.
  task.setGains(ok, 2.0 * ok);
  Eigen::VectorXd g = ok;
  g[0] = -3.0;
  EXPECT_THROW(task.setGains(g, ok), std::invalid_argument);
  EXPECT_EQ(task.kp(), ok);
  EXPECT_EQ(task.kd(), 2.0 * ok);
  // Zero gains are allowed.
  EXPECT_NO_THROW(task.setGains(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)));
  AngularMomentumTask am;
  EXPECT_THROW(am.setGain(-1.0), std::invalid_argument);
  EXPECT_THROW(am.setGain(nan), std::invalid_argument);
}

TEST(MotionTaskGains, SetMaskRejectsWrongSize) {
  SE3Task task("t", talos(), talos().requireFrame("base_link"));
  EXPECT_THROW(task.setMask(Eigen::VectorXi::Ones(3)), std::invalid_argument);
  EXPECT_EQ(task.dim(), 6);
  task.setMask(Eigen::VectorXi::Zero(6));
  EXPECT_EQ(task.dim(), 0);
  task.setMask(Eigen::VectorXi::Ones(6));
  EXPECT_EQ(task.dim(), 6);
}

}  // namespace
}  // namespace passid::wbc
