// The plant's Bullet objects (world, solver, colliders, world bodies), shared by its sources.
#pragma once

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "passid/sim_bridge/plant.hpp"

namespace passid::sim_bridge {

/// Tags in btCollisionObject::getUserIndex2 telling the plant's objects apart.
enum ObjectTag : int { kTagGround = 1, kTagRobot = 2, kTagBody = 3 };

struct Plant::Bullet {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0.0};
  btCollisionObject ground;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<btMultiBodyJointMotor*> friction_motors;  ///< per joint, null when no friction
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
};

/// One robot link collider: a compound of the body's primitive shapes.
struct Plant::Collider {
  int body = 0;
  std::vector<std::unique_ptr<btCollisionShape>> children;
  std::unique_ptr<btCompoundShape> compound;
  std::unique_ptr<btMultiBodyLinkCollider> object;
  std::vector<int> child_link;          ///< URDF link (model frame index) of each child
  std::vector<std::uint32_t> child_ft;  ///< bit i: child counts for F/T sensor i
  std::vector<char> child_allowed;      ///< child may touch the ground without a fall
};

struct Plant::WorldBody {
  BoxConfig config;
  std::unique_ptr<btBoxShape> shape;
  std::unique_ptr<btRigidBody> body;
  bool present = false;
  bool done = false;  ///< removed for good
};

struct Plant::Noise {
  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  double sample(const NoiseSpec& n) {
    return n.stddev > 0.0 ? n.bias + n.stddev * normal(rng) : n.bias;
  }
};

}  // namespace passid::sim_bridge
