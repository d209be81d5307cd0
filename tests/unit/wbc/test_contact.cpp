// Contact: generator T (eq. 7), friction pyramid and normal rows, release ramp, activation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "passid/dynamics/kinematics.hpp"
#include "passid/wbc/contact.hpp"
#include "test_support.hpp"

namespace passid::wbc {
namespace {

using dynamics::Vector3;
using dynamics::Vector6;
using testing::talos;

ContactConfig footConfig() {
  ContactConfig c;
  c.name = "left_foot";
  c.frame = "left_sole_link";
  c.vertices.resize(3, 4);
  c.vertices << 0.10, -0.11, -0.11, 0.10,  //
      0.069, 0.069, -0.069, -0.069,        //
      0.0, 0.0, 0.0, 0.0;
  c.mu = 0.3;
  c.min_normal_force = 5.0;
  c.max_normal_force = 1500.0;
  c.weight = 100.0;
  c.kp = 30.0;
  return c;
}

/// Rows of a contact evaluated at f: C f, l, u.
struct Evaluated {
  Eigen::VectorXd Cf, l, u;
};

Evaluated evaluate(const Contact& c, const Eigen::VectorXd& f) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Constant(c.numRows(), c.numForces(), 7.0);
  Evaluated e{Eigen::VectorXd(), Eigen::VectorXd::Constant(c.numRows(), 7.0),
              Eigen::VectorXd::Constant(c.numRows(), 7.0)};
  c.writeRows(C, e.l, e.u);
  e.Cf = C * f;
  return e;
}

/// Rows violated by more than tol.
std::vector<int> violated(const Evaluated& e, double tol = 1e-12) {
  std::vector<int> rows;
  for (int i = 0; i < e.Cf.size(); ++i)
    if (e.Cf[i] < e.l[i] - tol || e.Cf[i] > e.u[i] + tol) rows.push_back(i);
  return rows;
}

TEST(Contact, GeneratorMapsVertexForcesToTheWrenchAtTheFrame) {
  const Contact c(footConfig(), talos());
  ASSERT_EQ(c.numVertices(), 4);
  ASSERT_EQ(c.numForces(), 12);
  const Eigen::MatrixXd& T = c.generator();
  ASSERT_EQ(T.rows(), 6);
  ASSERT_EQ(T.cols(), 12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd f(12);
    for (int i = 0; i < 12; ++i) f[i] = u(rng);
    Vector3 force = Vector3::Zero(), torque = Vector3::Zero();
    for (int k = 0; k < 4; ++k) {
      const Vector3 p = footConfig().vertices.col(k), fk = f.segment<3>(3 * k);
      force += fk;
      torque += p.cross(fk);
    }
    const Vector6 w = T * f;
    EXPECT_LT((w.head<3>() - force).norm(), 1e-12);
    EXPECT_LT((w.tail<3>() - torque).norm(), 1e-12);
  }
  // A single vertex force: the wrench of a point force at that vertex.
  Eigen::VectorXd f = Eigen::VectorXd::Zero(12);
  f.segment<3>(3) << 0.0, 0.0, 100.0;  // vertex 1 at (-0.11, 0.069, 0)
  const Vector6 w = T * f;
  EXPECT_NEAR(w[2], 100.0, 1e-12);
  EXPECT_NEAR(w[3], 0.069 * 100.0, 1e-12);  // n_x = p_y f_z
  EXPECT_NEAR(w[4], 0.11 * 100.0, 1e-12);   // n_y = -p_x f_z
  EXPECT_NEAR(w[5], 0.0, 1e-12);
}

TEST(Contact, ConeRowsAcceptForcesInsideThePyramidAndRejectOutside) {
  Contact c(footConfig(), talos());
  c.activate(dynamics::SE3::Identity());
  ASSERT_EQ(c.numRows(), 17);
  const double mu = 0.3;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> fz(20.0, 200.0), frac(-0.99, 0.99), pick(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd f(12);
    for (int k = 0; k < 4; ++k) {
      const double z = fz(rng);
      f.segment<3>(3 * k) << frac(rng) * mu * z, frac(rng) * mu * z, z;
    }
    EXPECT_TRUE(violated(evaluate(c, f)).empty()) << f.transpose();
    // Push one tangential component of one vertex just outside: exactly that row fails.
    const int k = trial % 4, axis = (trial / 4) % 2;
    const double sign = pick(rng) < 0.5 ? -1.0 : 1.0;
    Eigen::VectorXd out = f;
    out[3 * k + axis] = sign * 1.01 * mu * f[3 * k + 2];
    const std::vector<int> rows = violated(evaluate(c, out));
    ASSERT_EQ(rows.size(), 1u) << out.transpose();
    EXPECT_EQ(rows[0], 4 * k + 2 * axis + (sign > 0 ? 0 : 1));
  }
  // On the boundary |f_t| = mu f_z: accepted.
  Eigen::VectorXd edge = Eigen::VectorXd::Zero(12);
  for (int k = 0; k < 4; ++k) edge.segment<3>(3 * k) << mu * 50.0, -mu * 50.0, 50.0;
  EXPECT_TRUE(violated(evaluate(c, edge), 1e-9).empty());
  // Pulling (f_z < 0) is outside every cone.
  Eigen::VectorXd pull = Eigen::VectorXd::Zero(12);
  pull[2] = -10.0;
  EXPECT_FALSE(violated(evaluate(c, pull)).empty());
  // The cone rows are one-sided: l = -inf, u = 0.
  const Evaluated e = evaluate(c, edge);
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(e.l[i], -std::numeric_limits<double>::infinity());
    EXPECT_EQ(e.u[i], 0.0);
  }
}

TEST(Contact, NormalRowBoundsTheTotalNormalForce) {
  Contact c(footConfig(), talos());
  // Inactive: bounded to 0.
  EXPECT_EQ(c.state(), Contact::State::Inactive);
  EXPECT_FALSE(c.inQp());
  Evaluated e = evaluate(c, Eigen::VectorXd::Zero(12));
  EXPECT_EQ(e.l[16], 0.0);
  EXPECT_EQ(e.u[16], 0.0);
  c.activate(dynamics::SE3::Identity());
  EXPECT_TRUE(c.inQp());
  auto total = [](double fz_each) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(12);
    for (int k = 0; k < 4; ++k) f[3 * k + 2] = fz_each;
    return f;
  };
  e = evaluate(c, total(100.0));
  EXPECT_EQ(e.l[16], 5.0);
  EXPECT_EQ(e.u[16], 1500.0);
  EXPECT_NEAR(e.Cf[16], 400.0, 1e-12);  // the row sums the normal components only
  EXPECT_TRUE(violated(e).empty());
  EXPECT_EQ(violated(evaluate(c, total(1.0))), std::vector<int>{16});    // 4 N < 5 N
  EXPECT_EQ(violated(evaluate(c, total(400.0))), std::vector<int>{16});  // 1600 N > 1500 N
  Eigen::VectorXd tangential = total(100.0);
  tangential[0] = 20.0;
  tangential[4] = -20.0;
  EXPECT_NEAR(evaluate(c, tangential).Cf[16], 400.0, 1e-12);
}

TEST(Contact, ReleaseRampsTheMaximumNormalForceLinearlyToZero) {
  Contact c(footConfig(), talos());
  c.activate(dynamics::SE3::Identity());
  const double t0 = 2.0, duration = 0.5, dt = 1e-3;
  EXPECT_FALSE(c.update(1.0));  // active: nothing to do
  EXPECT_EQ(c.maxNormalForce(), 1500.0);
  c.release(t0, duration);
  EXPECT_EQ(c.state(), Contact::State::Releasing);
  EXPECT_TRUE(c.inQp());
  EXPECT_EQ(c.minNormalForce(), 0.0);  // the lower bound goes at once, the upper one ramps
  int ended = 0, end_step = -1;
  double prev = c.maxNormalForce();
  for (int k = 0; k <= 1000; ++k) {
    const double t = t0 + k * dt;
    const bool done = c.update(t);
    if (done) {
      ++ended;
      end_step = k;
    }
    const double s = (t - t0) / duration;
    if (s < 1.0 - 1e-9) {
      EXPECT_FALSE(done) << "t " << t;
      EXPECT_EQ(c.state(), Contact::State::Releasing);
      EXPECT_NEAR(c.maxNormalForce(), 1500.0 * (1.0 - s), 1e-9) << "t " << t;
    } else if (s > 1.0 + 1e-9) {
      EXPECT_EQ(c.state(), Contact::State::Inactive);
      EXPECT_EQ(c.maxNormalForce(), 0.0);
    }
    EXPECT_LE(c.maxNormalForce(), prev);
    EXPECT_LE(prev - c.maxNormalForce(), 1500.0 * dt / duration + 1e-6);  // no jump
    prev = c.maxNormalForce();
  }
  EXPECT_EQ(ended, 1);
  EXPECT_NEAR(end_step, 500, 1);
  EXPECT_FALSE(c.inQp());
  const Evaluated e = evaluate(c, Eigen::VectorXd::Zero(12));
  EXPECT_EQ(e.l[16], 0.0);
  EXPECT_EQ(e.u[16], 0.0);
  // Releasing an inactive contact does nothing.
  c.release(5.0, 0.5);
  EXPECT_EQ(c.state(), Contact::State::Inactive);
  EXPECT_FALSE(c.update(5.1));
}

TEST(Contact, ReleaseWithoutDurationIsImmediate) {
  Contact c(footConfig(), talos());
  c.activate(dynamics::SE3::Identity());
  c.release(1.0, 0.0);
  EXPECT_EQ(c.state(), Contact::State::Inactive);
  EXPECT_EQ(c.maxNormalForce(), 0.0);
  EXPECT_EQ(c.minNormalForce(), 0.0);
}

TEST(Contact, ReleasingAgainNeverRaisesTheBound) {
  Contact c(footConfig(), talos());
  c.activate(dynamics::SE3::Identity());
  c.release(0.0, 1.0);
  c.update(0.6);
  const double at_repeat = c.maxNormalForce();
  EXPECT_NEAR(at_repeat, 600.0, 1e-9);
  // A repeated release command (e.g. from the planner) continues from the current bound.
  c.release(0.6, 1.0);
  double prev = at_repeat;
  for (double t = 0.6; t < 1.7; t += 0.01) {
    c.update(t);
    EXPECT_LE(c.maxNormalForce(), prev + 1e-9) << "t " << t;
    prev = c.maxNormalForce();
  }
  EXPECT_EQ(c.state(), Contact::State::Inactive);
}

TEST(Contact, ActivateSetsTheMotionTaskReferenceAndBounds) {
  const dynamics::Model& m = talos();
  Contact c(footConfig(), m);
  EXPECT_EQ(c.frame(), m.requireFrame("left_sole_link"));
  EXPECT_EQ(c.motionTask().frame(), c.frame());
  EXPECT_EQ(c.motionTask().name(), "left_foot");
  EXPECT_EQ(c.motionTask().weight(), 100.0);
  EXPECT_EQ(c.motionTask().kp(), Eigen::VectorXd::Constant(6, 30.0));
  EXPECT_NEAR((c.motionTask().kd() - Eigen::VectorXd::Constant(6, 2.0 * std::sqrt(30.0))).norm(),
              0.0, 1e-15);
  dynamics::Data d(m);
  dynamics::forwardKinematics(m, d, testing::halfSitting());
  dynamics::SE3 placement = dynamics::framePlacement(m, d, c.frame());
  placement.p.x() += 0.05;
  c.activate(placement);
  EXPECT_EQ(c.state(), Contact::State::Active);
  EXPECT_EQ(c.motionTask().referencePlacement().p, placement.p);
  EXPECT_EQ(c.motionTask().referencePlacement().R, placement.R);
  EXPECT_EQ(c.maxNormalForce(), 1500.0);
  EXPECT_EQ(c.minNormalForce(), 5.0);
  // Re-activation during a release restores the full bound.
  c.release(0.0, 1.0);
  c.update(0.5);
  c.activate(placement);
  EXPECT_EQ(c.state(), Contact::State::Active);
  EXPECT_EQ(c.maxNormalForce(), 1500.0);
  EXPECT_FALSE(c.update(2.0));
  // An explicit kd is kept.
  ContactConfig cfg = footConfig();
  cfg.kd = 3.0;
  EXPECT_EQ(Contact(cfg, m).motionTask().kd(), Eigen::VectorXd::Constant(6, 3.0));
}

TEST(Contact, ConstructorRejectsBadConfigurations) {
  const dynamics::Model& m = talos();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expectRejected = [&](ContactConfig c, const std::string& needle) {
    try {
      Contact contact(c, m);
      ADD_FAILURE() << "accepted; expected an error naming '" << needle << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  ContactConfig c = footConfig();
  c.frame = "no_such_link";
  expectRejected(c, "no_such_link");
  c = footConfig();
  c.vertices.resize(3, 0);
  expectRejected(c, "vertex");
  c = footConfig();
  c.vertices(1, 2) = nan;
  expectRejected(c, "vertex");
  for (double mu : {0.0, -0.3, nan}) {
    c = footConfig();
    c.mu = mu;
    expectRejected(c, "mu");
  }
  c = footConfig();
  c.min_normal_force = -1.0;
  expectRejected(c, "normal force");
  c = footConfig();
  c.min_normal_force = 2000.0;
  expectRejected(c, "normal force");
  c = footConfig();
  c.max_normal_force = std::numeric_limits<double>::infinity();
  expectRejected(c, "normal force");
  // A single point contact is fine.
  c = footConfig();
  c.vertices = Eigen::Matrix3Xd::Zero(3, 1);
  const Contact point(c, m);
  EXPECT_EQ(point.numRows(), 5);
  EXPECT_EQ(point.generator().topRows<3>(), Eigen::Matrix3d::Identity());
}

}  // namespace
}  // namespace passid::wbc
