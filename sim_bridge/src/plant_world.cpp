// The plant's world bodies: boxes added and removed at configured times or on demand.
#include <Eigen/Geometry>

#include "passid/sim_bridge/bullet_conversions.hpp"
#include "plant_internal.hpp"

namespace passid::sim_bridge {

namespace {
constexpr double kTimeTolerance = 1e-9;  // schedule times are compared with this slack
}

void Plant::addBody(const BoxConfig& box) {
  if (box.name.empty()) throw ConfigError("Plant::addBody: a body needs a name");
  if (!(box.mass >= 0.0) || !std::isfinite(box.mass))
    throw ConfigError("Plant::addBody: body '" + box.name + "': field 'mass': value " +
                      std::to_string(box.mass) + " must be >= 0 (0 = static)");
  if (!(box.size.minCoeff() > 0.0))
    throw ConfigError("Plant::addBody: body '" + box.name + "': field 'size' must be > 0");
  for (const auto& b : bodies_)
    if (b->config.name == box.name && !b->done)
      throw ConfigError("Plant::addBody: a body named '" + box.name + "' already exists");
  auto b = std::make_unique<WorldBody>();
  b->config = box;
  b->shape = std::make_unique<btBoxShape>(toBt(0.5 * box.size));
  b->shape->setMargin(std::min(config_.contact.collision_margin, 0.25 * box.size.minCoeff()));
  btVector3 inertia(0, 0, 0);
  if (box.mass > 0.0) b->shape->calculateLocalInertia(box.mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(box.mass, nullptr, b->shape.get(), inertia);
  info.m_friction = box.friction;
  info.m_restitution = box.restitution;
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  const Eigen::Quaterniond q(box.quaternion_xyzw[3], box.quaternion_xyzw[0], box.quaternion_xyzw[1],
                             box.quaternion_xyzw[2]);
  info.m_startWorldTransform =
      btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBt(box.position));
  b->body = std::make_unique<btRigidBody>(info);
  b->body->setUserIndex2(kTagBody);
  b->body->setActivationState(DISABLE_DEACTIVATION);
  bodies_.push_back(std::move(b));
  if (box.add_at <= time_ + kTimeTolerance && box.remove_at > time_ + kTimeTolerance)
    insertBody(*bodies_.back());
}

void Plant::insertBody(WorldBody& b) {
  if (b.present || b.done) return;
  bt_->world.addRigidBody(b.body.get());
  b.present = true;
}

void Plant::extractBody(WorldBody& b) {
  if (b.present) bt_->world.removeRigidBody(b.body.get());  // also drops its contact manifolds
  b.present = false;
  b.done = true;
}

Plant::WorldBody& Plant::findBody(const std::string& name, const char* what) {
  return const_cast<WorldBody&>(static_cast<const Plant&>(*this).findBody(name, what));
}

const Plant::WorldBody& Plant::findBody(const std::string& name, const char* what) const {
  for (const auto& b : bodies_)
    if (b->config.name == name && !b->done) return *b;
  std::string known;
  for (const auto& b : bodies_)
    if (!b->done) known += (known.empty() ? "" : ", ") + b->config.name;
  throw ConfigError(std::string("Plant::") + what + ": unknown body '" + name +
                    "' (bodies: " + (known.empty() ? "none" : known) + ")");
}

void Plant::removeBody(const std::string& name) {
  extractBody(findBody(name, "removeBody"));
}

bool Plant::hasBody(const std::string& name) const {
  for (const auto& b : bodies_)
    if (b->config.name == name && b->present) return true;
  return false;
}

WorldBodyState Plant::bodyState(const std::string& name) const {
  const WorldBody& b = findBody(name, "bodyState");
  const btTransform& T = b.body->getWorldTransform();
  WorldBodyState s;
  s.position = toEigen(T.getOrigin());
  const btQuaternion r = T.getRotation();
  s.orientation = Eigen::Quaterniond(r.w(), r.x(), r.y(), r.z());
  s.linear_velocity = toEigen(b.body->getLinearVelocity());
  s.angular_velocity = toEigen(b.body->getAngularVelocity());
  return s;
}

void Plant::applyBodyForce(const std::string& name, const Eigen::Vector3d& force) {
  WorldBody& b = findBody(name, "applyBodyForce");
  if (b.config.mass > 0.0 && b.present) b.body->applyCentralForce(toBt(force));
}

void Plant::updateWorldSchedule() {
  for (auto& b : bodies_) {
    if (b->done) continue;
    if (b->present && b->config.remove_at <= time_ + kTimeTolerance)
      extractBody(*b);
    else if (!b->present && b->config.add_at <= time_ + kTimeTolerance)
      insertBody(*b);
  }
}

}  // namespace passid::sim_bridge
