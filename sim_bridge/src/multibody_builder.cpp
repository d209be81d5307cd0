// Model -> btMultiBody (principal-axes link frames at the coms), state and acceleration maps.
#include "passid/sim_bridge/multibody_builder.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <LinearMath/btAlignedObjectArray.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <string>

#include "passid/sim_bridge/bullet_conversions.hpp"

namespace passid::sim_bridge {

using dynamics::Matrix3;
using dynamics::SE3;
using dynamics::Vector3;

struct BulletMultiBody::Workspace {
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
};

namespace {

std::string bodyName(const dynamics::Model& model, int body) {
  std::string name = "body " + std::to_string(body);
  if (body < static_cast<int>(model.body_names.size()))
    name += " ('" + model.body_names[body] + "'";
  else
    return name;
  if (body == 0)
    name += ", the free-flyer base)";
  else if (body - 1 < static_cast<int>(model.joint_names.size()))
    name += ", moved by joint '" + model.joint_names[body - 1] + "')";
  else
    name += ")";
  return name;
}

void checkModel(const dynamics::Model& model) {
  const int nb = model.nbodies();
  const auto sized = [nb](std::size_t n) { return static_cast<int>(n) == nb; };
  if (model.nj < 0 || !sized(model.parent.size()) || !sized(model.joint_placement.size()) ||
      !sized(model.axis.size()) || !sized(model.inertia.size()))
    throw BuildError("sim_bridge: inconsistent model '" + model.name +
                     "' (per-body arrays do not have nj + 1 entries)");
  if (model.nq != 7 + model.nj || model.nv != 6 + model.nj)
    throw BuildError("sim_bridge: model '" + model.name + "' is not free-flyer + revolute");
  if (model.parent[0] != -1)
    throw BuildError("sim_bridge: body 0 of model '" + model.name + "' must be the root");
  for (int i = 1; i < nb; ++i) {
    if (model.parent[i] < 0 || model.parent[i] >= i)
      throw BuildError("sim_bridge: " + bodyName(model, i) +
                       " has a parent that does not precede it");
    const double n = model.axis[i].norm();
    if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-9)
      throw BuildError("sim_bridge: " + bodyName(model, i) + " has a non-unit joint axis");
    const SE3& J = model.joint_placement[i];
    if (!J.R.allFinite() || !J.p.allFinite() || !(J.R.transpose() * J.R).isIdentity(1e-9) ||
        J.R.determinant() < 0.0)
      throw BuildError("sim_bridge: " + bodyName(model, i) + " has an invalid joint placement");
  }
}

}  // namespace

PrincipalInertia principalInertia(const dynamics::Inertia& inertia, double min_inertia_ratio,
                                  const std::string& what) {
  if (!std::isfinite(inertia.mass) || !(inertia.mass > 0.0)) {
    std::ostringstream msg;
    msg << "sim_bridge: " << what << " has mass " << inertia.mass
        << "; Bullet needs a positive mass for every link (massless bodies must be merged)";
    throw BuildError(msg.str());
  }
  const Matrix3 Ic = inertia.inertiaAtCom();
  if (!Ic.allFinite() || !inertia.first_moment.allFinite())
    throw BuildError("sim_bridge: " + what + " has a non-finite inertia");
  const Matrix3 sym = 0.5 * (Ic + Ic.transpose());
  Eigen::SelfAdjointEigenSolver<Matrix3> eig(sym);
  if (eig.info() != Eigen::Success)
    throw BuildError("sim_bridge: " + what + ": no principal axes found for its inertia");
  const Vector3 moments = eig.eigenvalues();  // ascending
  if (!(moments.minCoeff() > min_inertia_ratio * moments.maxCoeff()) ||
      !(moments.maxCoeff() > 0.0)) {
    std::ostringstream msg;
    msg << "sim_bridge: " << what << " has a singular inertia at its centre of mass "
        << "(principal moments " << moments.x() << ", " << moments.y() << ", " << moments.z()
        << " kg m^2); Bullet needs a positive-definite diagonal inertia for every link";
    throw BuildError(msg.str());
  }
  Matrix3 V = eig.eigenvectors();
  if (V.determinant() < 0.0) V.col(2) = -V.col(2);
  return {V, moments};
}

BulletMultiBody::BulletMultiBody(const dynamics::Model& model, const MultiBodyOptions& options)
    : model_(model), options_(options), ws_(std::make_unique<Workspace>()) {
  checkModel(model_);
  const int nb = model_.nbodies();
  const int nj = model_.nj;

  links_.resize(nb);
  for (int i = 0; i < nb; ++i) {
    const dynamics::Inertia& I = model_.inertia[i];
    const PrincipalInertia pi =
        principalInertia(I, options_.min_inertia_ratio, bodyName(model_, i));
    BulletLink& l = links_[i];
    l.body = i;
    l.link = linkIndex(i);
    l.mass = I.mass;
    l.principal_inertia = pi.moments;
    l.body_M_link = SE3{pi.axes, I.com()};
  }

  const BulletLink& base = links_[0];
  mb_ = std::make_unique<btMultiBody>(nj, base.mass, toBt(base.principal_inertia),
                                      /*fixedBase=*/false, options_.can_sleep);
  for (int i = 1; i < nb; ++i) {
    const int p = model_.parent[i];
    const BulletLink& child = links_[i];
    const BulletLink& parent = links_[p];
    const SE3& J = model_.joint_placement[i];
    const Matrix3& Vp = parent.body_M_link.R;
    const Matrix3& Vc = child.body_M_link.R;
    // Bullet: rotParentToThis maps parent-link vectors to child-link vectors at q = 0, i.e.
    // (Lp R Lc)^T with Lp R Lc = Vp^T J.R Vc. The pivot is the joint origin (= our body origin).
    const Matrix3 child_R_parent = Vc.transpose() * J.R.transpose() * Vp;
    const Vector3 parent_com_to_pivot = Vp.transpose() * (J.p - parent.body_M_link.p);
    const Vector3 pivot_to_child_com = Vc.transpose() * child.body_M_link.p;
    const Vector3 axis = Vc.transpose() * model_.axis[i];
    mb_->setupRevolute(linkIndex(i), child.mass, toBt(child.principal_inertia), linkIndex(p),
                       toBtQuaternion(child_R_parent), toBt(axis), toBt(parent_com_to_pivot),
                       toBt(pivot_to_child_com), /*disableParentCollision=*/true);
    btMultibodyLink& link = mb_->getLink(linkIndex(i));
    link.m_jointLowerLimit = model_.lower_position[i - 1];
    link.m_jointUpperLimit = model_.upper_position[i - 1];
    link.m_jointMaxForce = model_.effort_limit[i - 1];
    link.m_jointMaxVelocity = model_.velocity_limit[i - 1];
    link.m_jointDamping = 0.0;
    link.m_jointFriction = 0.0;
    link.m_linkName = model_.body_names[i].c_str();
    link.m_jointName = model_.joint_names[i - 1].c_str();
  }
  mb_->setBaseName(model_.body_names[0].c_str());
  mb_->finalizeMultiDof();
  mb_->setLinearDamping(options_.linear_damping);
  mb_->setAngularDamping(options_.angular_damping);
  mb_->setMaxCoordinateVelocity(options_.max_coordinate_velocity);
  mb_->setHasSelfCollision(options_.self_collision);
  mb_->setCanSleep(options_.can_sleep);
  mb_->setUseGyroTerm(true);
  mb_->useGlobalVelocities(false);
  mb_->useRK4Integration(false);

  a_ = Eigen::VectorXd::Zero(model_.nv);
  bullet_a_ = Eigen::VectorXd::Zero(6 + nj);
  setState(Eigen::VectorXd::Unit(model_.nq, 6), Eigen::VectorXd::Zero(model_.nv));
}

BulletMultiBody::~BulletMultiBody() = default;

void BulletMultiBody::setState(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (q.size() != model_.nq || v.size() != model_.nv)
    throw std::invalid_argument("BulletMultiBody::setState: q or v has the wrong size");
  const Matrix3 R = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
  const Vector3 p = q.head<3>();
  const Vector3 lin = v.head<3>(), ang = v.segment<3>(3);
  const SE3& bMl = links_[0].body_M_link;

  mb_->setBasePos(toBt(p + R * bMl.p));
  mb_->setWorldToBaseRot(toBtQuaternion((R * bMl.R).transpose()));
  mb_->setBaseOmega(toBt(R * ang));
  mb_->setBaseVel(toBt(R * (lin + ang.cross(bMl.p))));
  for (int j = 0; j < model_.nj; ++j) {
    mb_->setJointPos(j, q[7 + j]);
    mb_->setJointVel(j, v[6 + j]);
  }
}

void BulletMultiBody::getState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const {
  if (q.size() != model_.nq || v.size() != model_.nv)
    throw std::invalid_argument("BulletMultiBody::getState: q or v has the wrong size");
  const SE3& bMl = links_[0].body_M_link;
  const Matrix3 wRl = toRotation(mb_->getWorldToBaseRot()).transpose();
  const Matrix3 R = wRl * bMl.R.transpose();
  const Eigen::Quaterniond quat(R);
  q.head<3>() = toEigen(mb_->getBasePos()) - R * bMl.p;
  q.segment<4>(3) << quat.x(), quat.y(), quat.z(), quat.w();
  const Vector3 ang = R.transpose() * toEigen(mb_->getBaseOmega());
  v.head<3>() = R.transpose() * toEigen(mb_->getBaseVel()) - ang.cross(bMl.p);
  v.segment<3>(3) = ang;
  for (int j = 0; j < model_.nj; ++j) {
    q[7 + j] = mb_->getJointPos(j);
    v[6 + j] = mb_->getJointVel(j);
  }
}

Eigen::Matrix<double, 6, 1> BulletMultiBody::baseAccelerationFromBullet(
    const Eigen::Vector3d& omegadot_world, const Eigen::Vector3d& comddot_world) const {
  // With R the base orientation, c its com (base frame), w and v our base-frame angular and
  // linear velocities: omega_world = R w, so d/dt omega_world = R dw/dt; the com moves at
  // R (v + w x c), so comddot = R (dv/dt + w x (v + w x c) + dw/dt x c).
  const SE3& bMl = links_[0].body_M_link;
  const Matrix3 wRl = toRotation(mb_->getWorldToBaseRot()).transpose();
  const Matrix3 R = wRl * bMl.R.transpose();
  const Vector3& c = bMl.p;
  const Vector3 w = R.transpose() * toEigen(mb_->getBaseOmega());
  const Vector3 v = R.transpose() * toEigen(mb_->getBaseVel()) - w.cross(c);
  const Vector3 dw = R.transpose() * omegadot_world;
  Eigen::Matrix<double, 6, 1> a;
  a.head<3>() = R.transpose() * comddot_world - w.cross(v + w.cross(c)) - dw.cross(c);
  a.tail<3>() = dw;
  return a;
}

const Eigen::VectorXd& BulletMultiBody::computeAccelerations(
    const Eigen::Ref<const Eigen::VectorXd>& tau_joints, const Eigen::Vector3d& gravity) {
  if (tau_joints.size() != model_.nj)
    throw std::invalid_argument("BulletMultiBody::computeAccelerations: tau has the wrong size");
  const int nj = model_.nj;
  mb_->clearForcesAndTorques();
  mb_->addBaseForce(toBt(links_[0].mass * gravity));
  for (int j = 0; j < nj; ++j) {
    mb_->addLinkForce(j, toBt(links_[j + 1].mass * gravity));
    mb_->addJointTorque(j, tau_joints[j]);
  }
  // dt = 0: the ABA fills its output and leaves the velocities alone. In Bullet 3.24 the
  // output (6 + ndof values: world angular acceleration, world base-com acceleration, joint
  // accelerations) lives in scratch_r starting at index ndof.
  mb_->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, ws_->scratch_r, ws_->scratch_v,
                                                            ws_->scratch_m, false, false, false);
  mb_->clearForcesAndTorques();
  const int ndof = mb_->getNumDofs();
  const btScalar* out = &ws_->scratch_r[ndof];
  for (int k = 0; k < 6 + nj; ++k) bullet_a_[k] = out[k];

  a_.head<6>() = baseAccelerationFromBullet(bullet_a_.head<3>(), bullet_a_.segment<3>(3));
  a_.tail(nj) = bullet_a_.tail(nj);
  return a_;
}

const Eigen::VectorXd& BulletMultiBody::forwardDynamics(
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
    const Eigen::Ref<const Eigen::VectorXd>& tau_joints) {
  setState(q, v);
  return computeAccelerations(tau_joints, model_.gravity);
}

}  // namespace passid::sim_bridge
