// Frame Jacobians, velocities and drifts against finite differences along q (+) v t.
#include <gtest/gtest.h>

#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "test_support.hpp"

namespace passid::dynamics {
namespace {

using testing::RandomState;
using testing::relativeError;
using testing::talos;

constexpr ReferenceFrame kFrames[] = {ReferenceFrame::Local, ReferenceFrame::World,
                                      ReferenceFrame::LocalWorldAligned};
const char* kTestFrames[] = {"left_sole_link",     "right_sole_link", "wrist_left_ft_link",
                             "left_tool_tip_link", "base_link",       "head_2_link"};

/// q(t) = q (+) v t.
Eigen::VectorXd along(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                      double t) {
  Eigen::VectorXd out(m.nq);
  integrate(m, q, v, t, out);
  return out;
}

SE3 placementAt(const Model& m, Data& d, const Eigen::VectorXd& q, int frame) {
  forwardKinematics(m, d, q);
  return framePlacement(m, d, frame);
}

/// Twist of the frame expressed in rf, from finite differences of its placement.
Vector6 numericalTwist(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                       int frame, ReferenceFrame rf) {
  Data d(m);
  const double h = 1e-6;
  const SE3 M0 = placementAt(m, d, along(m, q, v, 0.0), frame);
  const SE3 Mp = placementAt(m, d, along(m, q, v, h), frame);
  const SE3 Mm = placementAt(m, d, along(m, q, v, -h), frame);
  const Vector3 pdot = (Mp.p - Mm.p) / (2 * h);
  const Vector3 w_local =
      (log6(M0.inverse() * Mp).angular - log6(M0.inverse() * Mm).angular) / (2 * h);
  const Vector3 w_world = M0.R * w_local;
  Vector6 out;
  switch (rf) {
    case ReferenceFrame::Local:
      out << M0.R.transpose() * pdot, w_local;
      break;
    case ReferenceFrame::LocalWorldAligned:
      out << pdot, w_world;
      break;
    case ReferenceFrame::World:
      out << pdot - w_world.cross(M0.p), w_world;
      break;
  }
  return out;
}

TEST(Kinematics, FrameJacobiansMatchFiniteDifferences) {
  const Model& m = talos();
  Data d(m);
  RandomState rs(m, 11);
  Matrix6X J(6, m.nv);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = rs.q(), v = rs.v();
    forwardKinematics(m, d, q, v);
    computeJointJacobians(m, d);
    for (const char* name : kTestFrames) {
      const int f = m.requireFrame(name);
      for (ReferenceFrame rf : kFrames) {
        frameJacobian(m, d, f, rf, J);
        const Vector6 Jv = J * v;
        EXPECT_LT(relativeError(Jv, numericalTwist(m, q, v, f, rf)), 1e-7) << name;
        EXPECT_LT(relativeError(frameVelocity(m, d, f, rf).toVector(), Jv), 1e-12) << name;
      }
    }
  }
}

TEST(Kinematics, DriftsMatchFiniteDifferencesOfTheVelocity) {
  const Model& m = talos();
  Data d(m), dp(m), dm(m);
  RandomState rs(m, 12);
  const double h = 1e-5;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = rs.q(), v = rs.v();
    forwardKinematics(m, d, q, v);
    forwardKinematics(m, dp, along(m, q, v, h), v);
    forwardKinematics(m, dm, along(m, q, v, -h), v);
    for (const char* name : kTestFrames) {
      const int f = m.requireFrame(name);
      // World and LocalWorldAligned: plain derivatives of the velocities (a = 0).
      for (ReferenceFrame rf : {ReferenceFrame::World, ReferenceFrame::LocalWorldAligned}) {
        const Vector6 num =
            (frameVelocity(m, dp, f, rf).toVector() - frameVelocity(m, dm, f, rf).toVector()) /
            (2 * h);
        EXPECT_LT(relativeError(frameDrift(m, d, f, rf).toVector(), num), 1e-6) << name;
      }
      // Local classical acceleration is the LocalWorldAligned one in the frame's axes.
      const Matrix3 R = framePlacement(m, d, f).R;
      const Motion lwa = frameDrift(m, d, f, ReferenceFrame::LocalWorldAligned);
      const Motion local = frameDrift(m, d, f, ReferenceFrame::Local);
      EXPECT_LT(relativeError(local.linear, R.transpose() * lwa.linear), 1e-12);
      EXPECT_LT(relativeError(local.angular, R.transpose() * lwa.angular), 1e-12);
    }
  }
}

TEST(Kinematics, AccelerationIsJacobianTimesAPlusDrift) {
  const Model& m = talos();
  Data d(m), d0(m);
  RandomState rs(m, 13);
  Matrix6X J(6, m.nv);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = rs.q(), v = rs.v(), a = rs.v();
    forwardKinematics(m, d, q, v, a);
    forwardKinematics(m, d0, q, v);
    computeJointJacobians(m, d0);
    for (const char* name : kTestFrames) {
      const int f = m.requireFrame(name);
      for (ReferenceFrame rf : kFrames) {
        frameJacobian(m, d0, f, rf, J);
        const Vector6 expected = J * a + frameDrift(m, d0, f, rf).toVector();
        EXPECT_LT(relativeError(frameAcceleration(m, d, f, rf).toVector(), expected), 1e-11);
      }
    }
  }
}

TEST(Kinematics, CycleTermsAgreeWithStandaloneCalls) {
  const Model& m = talos();
  Data d(m), ref(m);
  RandomState rs(m, 14);
  const Eigen::VectorXd q = rs.q(), v = rs.v();
  computeCycleTerms(m, d, q, v);
  forwardKinematics(m, ref, q, v);
  computeJointJacobians(m, ref);
  updateFramePlacements(m, ref);
  EXPECT_LT(relativeError(d.J, ref.J), 1e-14);
  for (std::size_t f = 0; f < m.frames.size(); ++f) {
    EXPECT_LT((d.oMf[f].p - ref.oMf[f].p).norm(), 1e-14);
    EXPECT_LT((d.oMf[f].R - ref.oMf[f].R).norm(), 1e-14);
  }
}

}  // namespace
}  // namespace passid::dynamics
