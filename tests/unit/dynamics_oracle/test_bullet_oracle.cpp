// Independent oracle: Bullet's btMultiBody ABA against passid::dynamics forwardDynamics on TALOS.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/energy.hpp"
#include "passid/dynamics/forward_dynamics.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/sim_bridge/bullet_conversions.hpp"
#include "passid/sim_bridge/multibody_builder.hpp"

namespace {

namespace fs = std::filesystem;
namespace dyn = passid::dynamics;
using passid::sim_bridge::BuildError;
using passid::sim_bridge::BulletMultiBody;

const fs::path kUrdf = fs::path(PASSID_CONFIG_DIR) / "robots" / "talos" / "talos.urdf";

const dyn::Model& Talos() {
  static const dyn::Model model = dyn::buildModelFromUrdfFile(kUrdf.string());
  return model;
}

/// Random contact-free states: any base pose (unit quaternion), joints within their limits,
/// base and joint velocities of a fast motion, joint torques within the effort limits.
struct RandomState {
  Eigen::VectorXd q, v, tau;  // tau: joint torques only (nj)
};

class StateSampler {
 public:
  explicit StateSampler(const dyn::Model& model, unsigned seed = 20261214)
      : model_(model), rng_(seed) {}

  RandomState next() {
    RandomState s;
    const int nj = model_.nj;
    s.q.resize(model_.nq);
    s.v.resize(model_.nv);
    s.tau.resize(nj);
    for (int k = 0; k < 3; ++k) s.q[k] = uniform(-2.0, 2.0);
    Eigen::Vector4d quat;
    do {
      for (int k = 0; k < 4; ++k) quat[k] = normal_(rng_);
    } while (quat.norm() < 1e-3);
    s.q.segment<4>(3) = quat.normalized();
    for (int k = 0; k < 3; ++k) s.v[k] = uniform(-2.0, 2.0);
    for (int k = 3; k < 6; ++k) s.v[k] = uniform(-3.0, 3.0);
    for (int j = 0; j < nj; ++j) {
      const double lo = bounded(model_.lower_position[j], -M_PI);
      const double hi = bounded(model_.upper_position[j], M_PI);
      s.q[7 + j] = uniform(lo, hi);
      const double vmax = bounded(model_.velocity_limit[j], 5.0);
      s.v[6 + j] = uniform(-vmax, vmax);
      const double tmax = bounded(model_.effort_limit[j], 100.0);
      s.tau[j] = uniform(-tmax, tmax);
    }
    return s;
  }

 private:
  static double bounded(double x, double fallback) { return std::isfinite(x) ? x : fallback; }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }

  const dyn::Model& model_;
  std::mt19937_64 rng_;
  std::normal_distribution<> normal_;
};

Eigen::VectorXd fullTorque(const dyn::Model& model, const Eigen::VectorXd& tau_joints) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv);
  tau.tail(model.nj) = tau_joints;
  return tau;
}

TEST(BulletOracle, BuildsTalosWithTheModelsBodiesAndMasses) {
  const dyn::Model& model = Talos();
  BulletMultiBody plant(model);
  const btMultiBody& mb = plant.multiBody();
  ASSERT_EQ(mb.getNumLinks(), model.nj);
  ASSERT_EQ(mb.getNumDofs(), model.nj);
  EXPECT_FALSE(mb.hasFixedBase());
  EXPECT_FALSE(mb.hasSelfCollision());
  EXPECT_EQ(mb.getLinearDamping(), 0.0);
  EXPECT_EQ(mb.getAngularDamping(), 0.0);
  EXPECT_GE(mb.getMaxCoordinateVelocity(), 1e3);
  double mass = mb.getBaseMass();
  EXPECT_EQ(mb.getBaseMass(), model.inertia[0].mass);
  for (int i = 1; i < model.nbodies(); ++i) {
    EXPECT_EQ(mb.getParent(i - 1), model.parent[i] - 1) << model.body_names[i];
    EXPECT_EQ(mb.getLinkMass(i - 1), model.inertia[i].mass) << model.body_names[i];
    mass += mb.getLinkMass(i - 1);
  }
  EXPECT_NEAR(mass, model.total_mass, 1e-12 * model.total_mass);
}

TEST(BulletOracle, LinkFramesAreTheBodyComsWithPrincipalAxes) {
  // Geometry check independent of dynamics: at random configurations Bullet's link frames
  // sit at our body coms, rotated to the principal axes, and the inertias agree.
  const dyn::Model& model = Talos();
  BulletMultiBody plant(model);
  dyn::Data data(model);
  StateSampler sampler(model, 7);
  double worst = 0.0;
  for (int n = 0; n < 50; ++n) {
    const RandomState s = sampler.next();
    plant.setState(s.q, s.v);
    dyn::forwardKinematics(model, data, s.q);
    for (int i = 0; i < model.nbodies(); ++i) {
      const dyn::SE3 oMl = data.oMi[i] * plant.link(i).body_M_link;
      const int l = BulletMultiBody::linkIndex(i);
      const Eigen::Vector3d com =
          passid::sim_bridge::toEigen(plant.multiBody().localPosToWorld(l, btVector3(0, 0, 0)));
      worst = std::max(worst, (com - oMl.p).norm());
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
        const Eigen::Vector3d axis = passid::sim_bridge::toEigen(
            plant.multiBody().localDirToWorld(l, btVector3(e.x(), e.y(), e.z())));
        worst = std::max(worst, (axis - oMl.R.col(k)).norm());
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
  for (int i = 0; i < model.nbodies(); ++i) {
    const auto& l = plant.link(i);
    const Eigen::Matrix3d I =
        l.body_M_link.R * l.principal_inertia.asDiagonal() * l.body_M_link.R.transpose();
    EXPECT_LT((I - model.inertia[i].inertiaAtCom()).norm(), 1e-14) << model.body_names[i];
  }
}

TEST(BulletOracle, StateRoundTrip) {
  const dyn::Model& model = Talos();
  BulletMultiBody plant(model);
  StateSampler sampler(model, 11);
  Eigen::VectorXd q(model.nq), v(model.nv);
  for (int n = 0; n < 50; ++n) {
    RandomState s = sampler.next();
    plant.setState(s.q, s.v);
    plant.getState(q, v);
    // q and -q are the same orientation.
    if (q.segment<4>(3).dot(s.q.segment<4>(3)) < 0.0) q.segment<4>(3) *= -1.0;
    EXPECT_LT((q - s.q).norm(), 1e-12);
    EXPECT_LT((v - s.v).norm(), 1e-12 * std::max(1.0, s.v.norm()));
  }
}

TEST(BulletOracle, KineticEnergyFromBulletsLinkVelocitiesMatches) {
  // Checks the velocity map (Bullet's base velocities are world-frame com velocity and world
  // angular velocity) through Bullet's own link velocities, independently of the ABA.
  const dyn::Model& model = Talos();
  BulletMultiBody plant(model);
  dyn::Data data(model);
  StateSampler sampler(model, 17);
  std::vector<btVector3> omega(model.nbodies()), vel(model.nbodies());
  for (int n = 0; n < 50; ++n) {
    const RandomState s = sampler.next();
    plant.setState(s.q, s.v);
    const btMultiBody& mb = plant.multiBody();
    mb.compTreeLinkVelocities(omega.data(), vel.data());
    double kinetic = 0.0;
    for (int i = 0; i < model.nbodies(); ++i) {
      const Eigen::Vector3d w = passid::sim_bridge::toEigen(omega[i]);
      const Eigen::Vector3d c = passid::sim_bridge::toEigen(vel[i]);
      kinetic += 0.5 * (plant.link(i).mass * c.squaredNorm() +
                        w.dot(plant.link(i).principal_inertia.cwiseProduct(w)));
    }
    dyn::forwardKinematics(model, data, s.q, s.v);
    const double ours = dyn::kineticEnergy(model, data);
    EXPECT_NEAR(kinetic, ours, 1e-12 * std::max(1.0, ours));
  }
}

TEST(BulletOracle, AccelerationReadoutMatchesBulletsVelocityUpdate) {
  // The accelerations are read from the ABA's scratch output (dt = 0). Guard that reading:
  // with dt > 0 Bullet adds exactly that output times dt to its velocity vector.
  const dyn::Model& model = Talos();
  BulletMultiBody plant(model);
  StateSampler sampler(model, 13);
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> sv;
  btAlignedObjectArray<btMatrix3x3> sm;
  for (int n = 0; n < 20; ++n) {
    const RandomState s = sampler.next();
    plant.forwardDynamics(s.q, s.v, s.tau);
    const Eigen::VectorXd out = plant.bulletAccelerations();

    btMultiBody& mb = plant.multiBody();
    const int ndof = mb.getNumDofs();
    const Eigen::VectorXd before =
        Eigen::Map<const Eigen::VectorXd>(mb.getVelocityVector(), 6 + ndof);
    mb.clearForcesAndTorques();
    mb.addBaseForce(passid::sim_bridge::toBt(mb.getBaseMass() * model.gravity));
    for (int j = 0; j < ndof; ++j) {
      mb.addLinkForce(j, passid::sim_bridge::toBt(mb.getLinkMass(j) * model.gravity));
      mb.addJointTorque(j, s.tau[j]);
    }
    // Small enough that no velocity reaches Bullet's clamp (max coordinate velocity).
    const double dt = 1e-2;
    mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt, r, sv, sm, false, false, false);
    const Eigen::VectorXd after =
        Eigen::Map<const Eigen::VectorXd>(mb.getVelocityVector(), 6 + ndof);
    const Eigen::VectorXd delta = (after - before) / dt;
    // (after - before) / dt loses about eps * |v| / dt to rounding.
    const double tol = 1e-12 * std::max(1.0, out.norm()) + 1e-14 * before.norm() / dt;
    EXPECT_LT((delta - out).norm(), tol);
  }
}

TEST(BulletOracle, RandomStatesAgreeWithForwardDynamics) {
  const dyn::Model& model = Talos();
  BulletMultiBody plant(model);
  dyn::Data data(model);
  StateSampler sampler(model);
  constexpr int kStates = 1000;
  constexpr double kTol = 1e-8;
  double worst = 0.0, worst_base = 0.0, worst_joints = 0.0;
  int worst_index = -1, failures = 0;
  for (int n = 0; n < kStates; ++n) {
    const RandomState s = sampler.next();
    const Eigen::VectorXd ours =
        dyn::forwardDynamics(model, data, s.q, s.v, fullTorque(model, s.tau));
    const Eigen::VectorXd& bullet = plant.forwardDynamics(s.q, s.v, s.tau);
    const double scale = std::max(1.0, ours.norm());
    const double err = (bullet - ours).norm() / scale;
    worst_base = std::max(worst_base, (bullet.head<6>() - ours.head<6>()).norm() / scale);
    worst_joints =
        std::max(worst_joints, (bullet.tail(model.nj) - ours.tail(model.nj)).norm() / scale);
    if (err > worst) {
      worst = err;
      worst_index = n;
    }
    if (!(err <= kTol) && failures++ < 3) {
      ADD_FAILURE() << "state " << n << ": relative error " << err << "\n q = " << s.q.transpose()
                    << "\n v = " << s.v.transpose() << "\n ours   = " << ours.transpose()
                    << "\n bullet = " << bullet.transpose();
    }
  }
  std::cout << "[ oracle   ] " << kStates << " random states: worst relative error " << worst
            << " (state " << worst_index << "; base rows " << worst_base << ", joint rows "
            << worst_joints << ")" << std::endl;
  ::testing::Test::RecordProperty("worst_relative_error", std::to_string(worst));
  EXPECT_LE(worst, kTol);
}

TEST(BulletOracle, AgreesAwayFromTheWorldOrigin) {
  // Free-floating dynamics do not depend on where the robot stands. Bullet works in com frames
  // and is exactly invariant; this bounds how much ours loses when the base is 10 m away (a
  // large room), where numbers about the world origin cancel.
  const dyn::Model& model = Talos();
  BulletMultiBody plant(model);
  dyn::Data data(model);
  StateSampler sampler(model, 23);
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    RandomState s = sampler.next();
    s.q.head<3>() += Eigen::Vector3d(10.0, -6.0, 0.0);
    const Eigen::VectorXd ours =
        dyn::forwardDynamics(model, data, s.q, s.v, fullTorque(model, s.tau));
    const Eigen::VectorXd& bullet = plant.forwardDynamics(s.q, s.v, s.tau);
    worst = std::max(worst, (bullet - ours).norm() / std::max(1.0, ours.norm()));
  }
  std::cout << "[ oracle   ] base ~12 m from the origin: worst relative error " << worst
            << std::endl;
  EXPECT_LE(worst, 1e-8);
}

TEST(BulletOracle, RejectsAMasslessBody) {
  dyn::Model model = Talos();
  const int body = 5;
  model.inertia[body] = dyn::Inertia::Zero();
  try {
    BulletMultiBody plant(model);
    FAIL() << "a massless body was accepted";
  } catch (const BuildError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(model.body_names[body]), std::string::npos) << what;
    EXPECT_NE(what.find("mass"), std::string::npos) << what;
  }
}

TEST(BulletOracle, RejectsASingularInertia) {
  dyn::Model model = Talos();
  // A point mass (zero inertia at its com), then a thin rod (one zero principal moment).
  const int body = 3;
  const Eigen::Vector3d c(0.01, 0.02, -0.03);
  for (const Eigen::Vector3d& moments :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e-3, 1e-3, 0)}) {
    model.inertia[body] = dyn::Inertia::FromCom(1.5, c, moments.asDiagonal().toDenseMatrix());
    try {
      BulletMultiBody plant(model);
      FAIL() << "a singular inertia was accepted";
    } catch (const BuildError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(model.body_names[body]), std::string::npos) << what;
      EXPECT_NE(what.find("singular"), std::string::npos) << what;
    }
  }
  // The base too.
  model = Talos();
  model.inertia[0] = dyn::Inertia::FromCom(10.0, c, Eigen::Matrix3d::Zero());
  EXPECT_THROW(BulletMultiBody plant(model), BuildError);
}

}  // namespace
