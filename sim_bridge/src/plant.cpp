// The plant: construction, torque-driven stepping, reset and state placement.
#include "passid/sim_bridge/plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/sim_bridge/bullet_conversions.hpp"
#include "plant_internal.hpp"

namespace passid::sim_bridge {

namespace {

dynamics::Model loadModel(const PlantConfig& config) {
  validate(config);
  try {
    dynamics::Model model = dynamics::buildModelFromUrdfFile(config.urdf);
    model.gravity = config.gravity;
    return model;
  } catch (const dynamics::ModelError& e) {
    throw ConfigError(config.source + ": robot model '" + config.urdf + "': " + e.what());
  }
}

}  // namespace

Plant::Plant(PlantConfig config)
    : config_(std::move(config)), model_(loadModel(config_)), data_(model_) {
  robot_ = std::make_unique<BulletMultiBody>(model_);
  noise_ = std::make_unique<Noise>();
  const int nj = model_.nj;
  q_ = Eigen::VectorXd::Zero(model_.nq);
  v_ = Eigen::VectorXd::Zero(model_.nv);
  tau_applied_ = Eigen::VectorXd::Zero(nj);
  friction_torque_ = Eigen::VectorXd::Zero(nj);
  readings_.joint_position = Eigen::VectorXd::Zero(nj);
  readings_.joint_velocity = Eigen::VectorXd::Zero(nj);
  readings_.joint_torque = Eigen::VectorXd::Zero(nj);
  actuators_ = std::make_unique<ActuatorModel>(nj, config_.actuators, config_.time_step);
  encoders_ = std::make_unique<EncoderModel>(nj, config_.encoders, config_.time_step);
  command_ = sensed_q_ = sensed_v_ = Eigen::VectorXd::Zero(nj);
  checkNames();
  bt_ = std::make_unique<Bullet>();
  buildWorld();
  buildColliders();
  buildJointConstraints();
  reset();
}

Plant::~Plant() {
  if (!bt_) return;
  for (auto& b : bodies_)
    if (b->present) bt_->world.removeRigidBody(b->body.get());
  for (auto& c : bt_->constraints) bt_->world.removeMultiBodyConstraint(c.get());
  for (auto& c : colliders_) bt_->world.removeCollisionObject(c->object.get());
  bt_->world.removeMultiBody(&robot_->multiBody());
  if (config_.ground.enabled) bt_->world.removeCollisionObject(&bt_->ground);
  robot_->multiBody().setBaseCollider(nullptr);
  for (int j = 0; j < model_.nj; ++j) robot_->multiBody().getLink(j).m_collider = nullptr;
}

void Plant::checkNames() {
  const auto fail = [this](const std::string& field, const std::string& what) {
    throw ConfigError(config_.source + ": field '" + field + "': " + what);
  };
  q_half_sitting_ = Eigen::VectorXd::Zero(model_.nq);
  q_half_sitting_.head<3>() = config_.half_sitting_base_position;
  q_half_sitting_.segment<4>(3) = config_.half_sitting_base_quaternion_xyzw.normalized();
  for (const auto& [name, value] : config_.half_sitting_joints) {
    const auto j = model_.jointId(name);
    if (!j)
      fail("half_sitting.joints." + name,
           "unknown joint '" + name + "' (" + config_.robot_yaml + ")");
    q_half_sitting_[7 + *j] = value;
  }
  damping_ = Eigen::VectorXd::Constant(model_.nj, config_.joint_default.damping);
  friction_ = Eigen::VectorXd::Constant(model_.nj, config_.joint_default.friction);
  for (const auto& [name, f] : config_.joint_overrides) {
    const auto j = model_.jointId(name);
    if (!j) fail("joints.overrides." + name, "unknown joint '" + name + "'");
    damping_[*j] = f.damping;
    friction_[*j] = f.friction;
  }
  // Explicit viscous damping is stable while d dt stays below the joint's effective inertia
  // 1 / (M^-1)_jj: refuse values that would make the joint's velocity change sign in a step.
  const Eigen::MatrixXd& M = dynamics::crba(model_, data_, q_half_sitting_);
  const Eigen::MatrixXd Minv = M.llt().solve(Eigen::MatrixXd::Identity(model_.nv, model_.nv));
  for (int j = 0; j < model_.nj; ++j) {
    const double inertia = 1.0 / Minv(6 + j, 6 + j);
    if (damping_[j] * config_.time_step > 0.5 * inertia) {
      std::ostringstream msg;
      msg << "damping " << damping_[j] << " N.m.s/rad of joint '" << model_.joint_names[j]
          << "' is too large for explicit integration at dt = " << config_.time_step
          << " s (effective inertia " << inertia << " kg.m^2; at most "
          << 0.5 * inertia / config_.time_step << ")";
      fail(config_.joint_overrides.count(model_.joint_names[j])
               ? "joints.overrides." + model_.joint_names[j]
               : std::string("joints.default"),
           msg.str());
    }
  }
  const auto frame = [&](const std::string& name, const std::string& field) {
    const auto f = model_.frameId(name);
    if (!f) fail(field, "unknown frame/link '" + name + "' (not in " + config_.urdf + ")");
    return *f;
  };
  imu_frame_ = frame(config_.imu_frame, "sensors.imu_frame");
  ft_frames_.clear();
  for (std::size_t i = 0; i < config_.force_torque.size(); ++i) {
    const std::string f = "sensors.force_torque[" + std::to_string(i) + "]";
    ft_frames_.push_back(frame(config_.force_torque[i].frame, f + ".frame"));
    frame(config_.force_torque[i].measured_subtree, f + ".measured_subtree");
  }
  for (std::size_t i = 0; i < config_.fall.allowed_ground_links.size(); ++i)
    frame(config_.fall.allowed_ground_links[i],
          "fall_detection.allowed_ground_links[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < config_.sole_frames.size(); ++i)
    frame(config_.sole_frames[i], "contacts.feet.frames (" + config_.robot_yaml + ")");
  ft_world_.assign(ft_frames_.size(), Vector6::Zero());
  ft_truth_.assign(ft_frames_.size(), Vector6::Zero());
  readings_.force_torque.assign(ft_frames_.size(), Vector6::Zero());
}

void Plant::buildWorld() {
  btContactSolverInfo& info = bt_->world.getSolverInfo();
  info.m_numIterations = config_.solver.iterations;
  info.m_erp2 = config_.solver.erp2;
  info.m_splitImpulse = config_.solver.split_impulse;
  info.m_warmstartingFactor = config_.solver.warm_starting_factor;
  info.m_articulatedWarmstartingFactor = config_.solver.warm_starting_factor;
  info.m_timeStep = config_.time_step;
  info.m_leastSquaresResidualThreshold = config_.solver.residual_threshold;
  info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_SIMD;
  if (config_.solver.friction_directions == 2)
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  info.m_restitution = 0.0;
  // A flat face on a plane gets its full manifold in one step instead of one point per step.
  bt_->collision_config.setPlaneConvexMultipointIterations(3, 3);
  bt_->world.setGravity(toBt(config_.gravity));
  bt_->world.addMultiBody(&robot_->multiBody());
  if (config_.ground.enabled) {
    bt_->ground_shape = btStaticPlaneShape(btVector3(0, 0, 1), config_.ground.height);
    bt_->ground.setCollisionShape(&bt_->ground_shape);
    bt_->ground.setFriction(config_.ground.friction);
    bt_->ground.setRestitution(config_.ground.restitution);
    bt_->ground.setUserIndex2(kTagGround);
    bt_->world.addCollisionObject(&bt_->ground, btBroadphaseProxy::StaticFilter,
                                  btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  }
}

void Plant::buildJointConstraints() {
  btMultiBody& mb = robot_->multiBody();
  bt_->friction_motors.assign(model_.nj, nullptr);
  for (int j = 0; j < model_.nj; ++j) {
    if (friction_[j] > 0.0) {
      // Coulomb friction as Bullet suggests: a velocity motor towards 0 whose impulse is capped
      // at friction * dt (a constraint, so it sticks without chattering).
      auto motor =
          std::make_unique<btMultiBodyJointMotor>(&mb, j, 0.0, friction_[j] * config_.time_step);
      bt_->friction_motors[j] = motor.get();
      bt_->world.addMultiBodyConstraint(motor.get());
      bt_->constraints.push_back(std::move(motor));
    }
    if (config_.joint_position_limits) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(
          &mb, j, model_.lower_position[j], model_.upper_position[j]);
      bt_->world.addMultiBodyConstraint(limit.get());
      bt_->constraints.push_back(std::move(limit));
    }
  }
}

void Plant::step(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  if (tau.size() != model_.nj)
    throw std::invalid_argument("Plant::step: tau has " + std::to_string(tau.size()) +
                                " entries, the robot has " + std::to_string(model_.nj) + " joints");
  updateWorldSchedule();
  btMultiBody& mb = robot_->multiBody();
  // The command through the actuators (delay, lag; README.md), then the motors' torque limit.
  for (int j = 0; j < model_.nj; ++j) command_[j] = std::isfinite(tau[j]) ? tau[j] : 0.0;
  const Eigen::VectorXd& produced = actuators_->step(command_);
  for (int j = 0; j < model_.nj; ++j) {
    const double limit = model_.effort_limit[j];
    const double t = std::clamp(produced[j], -limit, limit);
    const double damping = -damping_[j] * mb.getJointVel(j);
    tau_applied_[j] = t;
    friction_torque_[j] = damping;
    mb.addJointTorque(j, t + damping);
  }
  bt_->world.stepSimulation(config_.time_step, 0, config_.time_step);
  time_ += config_.time_step;
  for (int j = 0; j < model_.nj; ++j)
    if (bt_->friction_motors[j])
      friction_torque_[j] += bt_->friction_motors[j]->getAppliedImpulse(0) / config_.time_step;
  readState();
  readContacts();
  readSensors(false);
  checkFall();
}

void Plant::syncBullet() {
  btMultiBody& mb = robot_->multiBody();
  mb.forwardKinematics(bt_->scratch_q, bt_->scratch_v);
  mb.updateCollisionObjectWorldTransforms(bt_->scratch_q, bt_->scratch_v);
  for (auto& c : colliders_) {
    bt_->world.updateSingleAabb(c->object.get());
  }
}

void Plant::forgetContacts() {
  for (auto& c : colliders_)
    if (btBroadphaseProxy* proxy = c->object->getBroadphaseHandle())
      bt_->broadphase.getOverlappingPairCache()->cleanProxyFromPairs(proxy, &bt_->dispatcher);
}

void Plant::setState(const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v) {
  robot_->setState(q, v);
  syncBullet();
  forgetContacts();
  readState();
  for (auto& f : ft_world_) f.setZero();
  total_contact_.setZero();
  tau_applied_.setZero();
  friction_torque_.setZero();
  actuators_->reset();
  readSensors(true);
}

void Plant::reset() {
  // Half-sitting, then the base lowered or raised so that the lowest sole is on the ground.
  // (Idempotent: halfSitting() is this placed configuration.)
  if (config_.ground.enabled) {
    dynamics::forwardKinematics(model_, data_, q_half_sitting_);
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& name : config_.sole_frames)
      lowest =
          std::min(lowest, dynamics::framePlacement(model_, data_, *model_.frameId(name)).p.z());
    q_half_sitting_[2] += config_.ground.height - lowest;
  }
  const Eigen::VectorXd q = q_half_sitting_;
  // The world as configured.
  for (auto& b : bodies_) extractBody(*b);
  bodies_.clear();
  time_ = 0.0;
  for (const auto& box : config_.boxes) addBody(box);
  fall_.reset();
  ground_touch_frame_ = -1;
  noise_->rng.seed(config_.noise.seed);
  setState(q, Eigen::VectorXd::Zero(model_.nv));
}

void Plant::readState() {
  robot_->getState(q_, v_);
}

void Plant::setFallCallback(std::function<void(const FallEvent&)> callback) {
  fall_callback_ = std::move(callback);
}

int Plant::forceTorqueIndex(const std::string& name) const {
  for (std::size_t i = 0; i < config_.force_torque.size(); ++i)
    if (config_.force_torque[i].name == name) return static_cast<int>(i);
  throw std::invalid_argument("Plant: no force/torque sensor named '" + name + "'");
}

}  // namespace passid::sim_bridge
