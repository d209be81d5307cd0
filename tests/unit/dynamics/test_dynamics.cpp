// RNEA, CRBA, forward dynamics, centroidal terms and energy: identities and round trips.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/energy.hpp"
#include "passid/dynamics/forward_dynamics.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/rnea.hpp"
#include "test_support.hpp"

namespace passid::dynamics {
namespace {

using testing::RandomState;
using testing::relativeError;
using testing::talos;

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 21);
  for (int trial = 0; trial < 50; ++trial) {
    crba(m, d, rs.q());
    EXPECT_LT((d.M - d.M.transpose()).norm(), 1e-12 * d.M.norm());
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d.M).eigenvalues();
    EXPECT_GT(eig.minCoeff(), 0.0);
    EXPECT_NEAR(d.M(0, 0), m.total_mass, 1e-9);  // base linear block is m I
  }
}

TEST(Dynamics, RneaEqualsMassMatrixTimesAPlusNonlinearEffects) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 22);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = rs.q(), v = rs.v(), a = rs.v();
    const Eigen::VectorXd tau = rnea(m, d, q, v, a);
    crba(m, d, q);
    nonLinearEffects(m, d, q, v);
    EXPECT_LT(relativeError(tau, d.M * a + d.nle), 1e-12);
    const Eigen::VectorXd h = d.nle;
    EXPECT_LT(relativeError(h, rnea(m, d, q, v, Eigen::VectorXd::Zero(m.nv))), 1e-12);
    computeGeneralizedGravity(m, d, q);
    EXPECT_LT(
        relativeError(d.g, rnea(m, d, q, Eigen::VectorXd::Zero(m.nv), Eigen::VectorXd::Zero(m.nv))),
        1e-12);
  }
}

TEST(Dynamics, ForwardDynamicsInvertsRnea) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 23);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = rs.q(), v = rs.v(), a = rs.v();
    const Eigen::VectorXd tau = rnea(m, d, q, v, a);
    EXPECT_LT(relativeError(forwardDynamics(m, d, q, v, tau), a), 1e-9);
  }
}

TEST(Dynamics, GravityIsTheGradientOfThePotentialEnergy) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 24);
  const Eigen::VectorXd q = rs.q();
  computeGeneralizedGravity(m, d, q);
  const Eigen::VectorXd g = d.g;
  const double h = 1e-6;
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(m.nv), qp(m.nq), qm(m.nq);
  for (int k = 0; k < m.nv; ++k) {
    dq.setZero();
    dq[k] = 1.0;
    integrate(m, q, dq, h, qp);
    integrate(m, q, dq, -h, qm);
    forwardKinematics(m, d, qp);
    const double ep = potentialEnergy(m, d);
    forwardKinematics(m, d, qm);
    EXPECT_NEAR((ep - potentialEnergy(m, d)) / (2 * h), g[k], 1e-6 * std::max(1.0, std::abs(g[k])));
  }
}

TEST(Dynamics, KineticEnergyIsHalfVMv) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 25);
  const Eigen::VectorXd q = rs.q(), v = rs.v();
  crba(m, d, q);
  forwardKinematics(m, d, q, v);
  EXPECT_NEAR(kineticEnergy(m, d), 0.5 * v.dot(d.M * v), 1e-10 * v.dot(d.M * v));
}

/// d/dt (kinetic + potential) = qdot^T tau along a trajectory driven by joint torques only.
TEST(Dynamics, EnergyBalanceAlongASimulatedTrajectory) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 26);
  Eigen::VectorXd q = rs.q(), v = rs.v(0.5);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv);
  for (int j = 0; j < m.nj; ++j) tau[6 + j] = 0.05 * m.effort_limit[j] * rs.uniform(-1.0, 1.0);
  auto energy = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    forwardKinematics(m, d, qq, vv);
    return kineticEnergy(m, d) + potentialEnergy(m, d);
  };
  const double dt = 2e-4;
  const int steps = 500;  // 0.1 s, classical RK4 on (q, v)
  const double e0 = energy(q, v);
  double work = 0.0;
  Eigen::VectorXd qk(m.nq);
  auto power = [&](const Eigen::VectorXd& vv) { return vv.tail(m.nj).dot(tau.tail(m.nj)); };
  for (int s = 0; s < steps; ++s) {
    const Eigen::VectorXd k1v = forwardDynamics(m, d, q, v, tau), k1q = v;
    integrate(m, q, k1q, dt / 2, qk);
    const Eigen::VectorXd v2 = v + dt / 2 * k1v;
    const Eigen::VectorXd k2v = forwardDynamics(m, d, qk, v2, tau), k2q = v2;
    integrate(m, q, k2q, dt / 2, qk);
    const Eigen::VectorXd v3 = v + dt / 2 * k2v;
    const Eigen::VectorXd k3v = forwardDynamics(m, d, qk, v3, tau), k3q = v3;
    integrate(m, q, k3q, dt, qk);
    const Eigen::VectorXd v4 = v + dt * k3v;
    const Eigen::VectorXd k4v = forwardDynamics(m, d, qk, v4, tau), k4q = v4;
    work += dt / 6 * (power(v) + 2 * power(v2) + 2 * power(v3) + power(v4));
    // Lie-group RK4 approximation: integrate the averaged velocity.
    const Eigen::VectorXd vbar = (k1q + 2 * k2q + 2 * k3q + k4q) / 6;
    integrate(m, q, vbar, dt, qk);
    q = qk;
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  const double e1 = energy(q, v);
  EXPECT_GT(std::abs(work), 1e-3);  // the torques did real work
  EXPECT_NEAR(e1 - e0, work, 1e-4 * std::max(1.0, std::abs(work)));
}

TEST(Centroidal, MomentumMatchesBodySums) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 31);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = rs.q(), v = rs.v();
    computeCentroidal(m, d, q, v);
    // Independent sum of the bodies' momenta about the com, in world axes.
    Vector3 lin = Vector3::Zero(), ang = Vector3::Zero(), com = Vector3::Zero();
    for (int i = 0; i < m.nbodies(); ++i)
      com += m.inertia[i].mass * d.oMi[i].act(m.inertia[i].com());
    com /= m.total_mass;
    for (int i = 0; i < m.nbodies(); ++i) {
      const Force h_world = d.oMi[i].act(m.inertia[i] * d.v[i]);  // about the world origin
      lin += h_world.linear;
      ang += h_world.angular - com.cross(h_world.linear);
    }
    EXPECT_LT((d.com - com).norm(), 1e-12);
    EXPECT_LT(relativeError(d.hg.head<3>(), lin), 1e-12);
    EXPECT_LT(relativeError(d.hg.tail<3>(), ang), 1e-12);
    EXPECT_LT(relativeError(d.vcom, lin / m.total_mass), 1e-12);
    Data d2(m);
    forwardKinematics(m, d2, q);
    EXPECT_LT((centerOfMass(m, d2) - com).norm(), 1e-12);
  }
}

TEST(Centroidal, ComJacobianAndDriftsMatchFiniteDifferences) {
  const Model& m = talos();
  Data d(m), dp(m), dm(m);
  RandomState rs(m, 32);
  const double h = 1e-5;
  Eigen::VectorXd qp(m.nq), qm(m.nq);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = rs.q(), v = rs.v();
    computeCentroidal(m, d, q, v);
    integrate(m, q, v, h, qp);
    integrate(m, q, v, -h, qm);
    computeCentroidal(m, dp, qp, v);
    computeCentroidal(m, dm, qm, v);
    EXPECT_LT(relativeError(d.Jcom * v, (dp.com - dm.com) / (2 * h)), 1e-7);
    EXPECT_LT(relativeError(d.acom_drift, (dp.vcom - dm.vcom) / (2 * h)), 1e-6);
    EXPECT_LT(relativeError(d.dAg_v, (dp.hg - dm.hg) / (2 * h)), 1e-6);
  }
}

/// Without external forces the centroidal momentum changes only by the weight: Newton-Euler
/// for the whole robot, hdot_G = [m g; 0] = Ag a + dAg v.
TEST(Centroidal, FreeFallMomentumRateIsTheWeight) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 33);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = rs.q(), v = rs.v();
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv);
    for (int j = 0; j < m.nj; ++j) tau[6 + j] = 20.0 * rs.uniform(-1.0, 1.0);
    const Eigen::VectorXd a = forwardDynamics(m, d, q, v, tau);
    computeCentroidal(m, d, q, v);
    Vector6 expected;
    expected << m.total_mass * m.gravity, Vector3::Zero();
    EXPECT_LT((d.Ag * a + d.dAg_v - expected).norm(), 1e-8 * m.total_mass * 9.81);
  }
}

TEST(Centroidal, CycleTermsMatchTheStandaloneAlgorithms) {
  const Model& m = talos();
  Data d(m), ref(m);
  RandomState rs(m, 34);
  const Eigen::VectorXd q = rs.q(), v = rs.v();
  computeCycleTerms(m, d, q, v);
  computeCentroidal(m, ref, q, v);
  EXPECT_LT(relativeError(d.M, ref.M), 1e-14);
  EXPECT_LT(relativeError(d.nle, ref.nle), 1e-14);
  EXPECT_LT(relativeError(d.Ag, ref.Ag), 1e-14);
  EXPECT_LT(relativeError(d.dAg_v, ref.dAg_v), 1e-14);
  EXPECT_LT(relativeError(d.Jcom, ref.Jcom), 1e-14);
}

TEST(Configuration, IntegrateAndDifferenceAreInverse) {
  const Model& m = talos();
  RandomState rs(m, 41);
  Eigen::VectorXd q1(m.nq), v1(m.nv);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q0 = rs.q(), v = rs.v(0.8);
    integrate(m, q0, v, 1.0, q1);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-14);
    difference(m, q0, q1, v1);
    EXPECT_LT(relativeError(v1, v), 1e-10);
  }
  // Tiny and near-pi rotations.
  for (double angle : {1e-9, 1e-5, 0.3, 3.1, 3.14159}) {
    Motion xi{Vector3(0.1, -0.2, 0.3), angle * Vector3(1, 2, -1).normalized()};
    const Motion back = log6(exp6(xi));
    EXPECT_LT((back.toVector() - xi.toVector()).norm(), 1e-9) << angle;
  }
}

}  // namespace
}  // namespace passid::dynamics
