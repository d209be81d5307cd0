// The robot's colliders: the URDF's primitive shapes, merged per body, in Bullet's com link frames.
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <algorithm>

#include "passid/sim_bridge/bullet_conversions.hpp"
#include "passid/sim_bridge/robot_geometry.hpp"
#include "plant_internal.hpp"

namespace passid::sim_bridge {

namespace {

std::unique_ptr<btCollisionShape> makeShape(const CollisionShape& s, double margin) {
  switch (s.type) {
    case CollisionShape::Type::Box: {
      const Eigen::Vector3d half = 0.5 * s.size;
      auto box = std::make_unique<btBoxShape>(toBt(half));
      box->setMargin(std::min(margin, 0.5 * half.minCoeff()));  // keeps the outer extents
      return box;
    }
    case CollisionShape::Type::Cylinder: {
      const Eigen::Vector3d half(s.size.x(), s.size.x(), 0.5 * s.size.z());
      auto cyl = std::make_unique<btCylinderShapeZ>(toBt(half));
      cyl->setMargin(std::min(margin, 0.5 * half.minCoeff()));
      return cyl;
    }
    case CollisionShape::Type::Sphere:
      return std::make_unique<btSphereShape>(s.size.x());
  }
  return nullptr;
}

btTransform toBtTransform(const dynamics::SE3& M) {
  return btTransform(toBtQuaternion(M.R), toBt(M.p));
}

}  // namespace

void Plant::buildColliders() {
  const std::vector<LinkGeometry> links = readRobotGeometry(config_.urdf);
  btMultiBody& mb = robot_->multiBody();
  for (int body = 0; body < model_.nbodies(); ++body) {
    auto c = std::make_unique<Collider>();
    c->body = body;
    c->compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
    const dynamics::SE3 link_M_body = robot_->link(body).body_M_link.inverse();
    for (const LinkGeometry& g : links) {
      const auto frame = model_.frameId(g.name);
      if (!frame || model_.frames[*frame].body != body) continue;
      std::uint32_t ft_mask = 0;
      for (std::size_t i = 0; i < config_.force_torque.size(); ++i)
        if (isInSubtree(links, g.name, config_.force_torque[i].measured_subtree))
          ft_mask |= 1u << i;
      const auto& allowed = config_.fall.allowed_ground_links;
      const bool ok = std::find(allowed.begin(), allowed.end(), g.name) != allowed.end();
      for (const CollisionShape& s : g.shapes) {
        // Shape frame in the Bullet link frame (principal axes at the body's com).
        const dynamics::SE3 M = link_M_body * model_.frames[*frame].placement * s.link_M_shape;
        c->children.push_back(makeShape(s, config_.contact.collision_margin));
        c->compound->addChildShape(toBtTransform(M), c->children.back().get());
        c->child_link.push_back(*frame);
        c->child_ft.push_back(ft_mask);
        c->child_allowed.push_back(ok ? 1 : 0);
      }
    }
    if (c->children.empty()) continue;
    const int link = BulletMultiBody::linkIndex(body);
    c->object = std::make_unique<btMultiBodyLinkCollider>(&mb, link);
    c->object->setCollisionShape(c->compound.get());
    c->object->setFriction(config_.contact.robot_friction);
    c->object->setRestitution(config_.contact.restitution);
    c->object->setRollingFriction(0.0);
    c->object->setSpinningFriction(0.0);
    c->object->setUserIndex(static_cast<int>(colliders_.size()));
    c->object->setUserIndex2(kTagRobot);
    if (link < 0)
      mb.setBaseCollider(c->object.get());
    else
      mb.getLink(link).m_collider = c->object.get();
    bt_->world.addCollisionObject(c->object.get(), btBroadphaseProxy::DefaultFilter,
                                  btBroadphaseProxy::AllFilter);
    colliders_.push_back(std::move(c));
  }
}

}  // namespace passid::sim_bridge
