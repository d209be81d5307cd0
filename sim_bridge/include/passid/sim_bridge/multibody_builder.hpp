// Builds a floating-base double-precision btMultiBody from a passid::dynamics::Model and maps
// states and accelerations between our coordinates and Bullet's.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "passid/dynamics/model.hpp"
#include "passid/sim_bridge/bullet_precision.hpp"

class btMultiBody;

namespace passid::sim_bridge {

/// Raised when a Model cannot become a btMultiBody (e.g. a body with zero mass or a singular
/// inertia: Bullet needs a positive mass and a positive-definite diagonal inertia per link).
class BuildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Settings of the multibody itself (contacts, colliders and the world come elsewhere).
/// The defaults replace Bullet's, which are wrong for a robot plant: Bullet damps every link
/// (linear and angular damping 0.04), clamps every coordinate velocity at 100 rad/s and
/// enables self-collision.
struct MultiBodyOptions {
  double linear_damping = 0.0;
  double angular_damping = 0.0;
  double max_coordinate_velocity = 1e4;  ///< [rad/s, m/s], only a guard against blow-ups
  bool self_collision = false;
  bool can_sleep = false;
  /// Bodies whose smallest principal inertia at the com is below this fraction of the largest
  /// are rejected as singular.
  double min_inertia_ratio = 1e-9;
};

/// How one of our bodies became a Bullet link.
struct BulletLink {
  int body = 0;                       ///< our body index (0 = base)
  int link = -1;                      ///< Bullet link index (-1 = base), always body - 1
  double mass = 0.0;                  ///< [kg]
  Eigen::Vector3d principal_inertia;  ///< diagonal inertia at the com, Bullet link axes
  dynamics::SE3 body_M_link;          ///< Bullet link frame (com, principal axes) in the body frame
};

/// A floating-base btMultiBody with the same bodies as a dynamics::Model: Bullet link i is our
/// body i + 1 (same order, same merged inertias), its frame is the principal-axes frame at the
/// body's com (Bullet assumes diagonal inertias about link frames at the com), and the base
/// likewise. Joints are revolute, set up from the model's joint placements and axes.
///
/// Bullet's coordinates (3.24, checked in btMultiBody.cpp): the base position is the base com
/// in the world; the base "world-to-base" quaternion maps world vectors into the base principal
/// frame; the base angular and linear velocities are WORLD-frame vectors (angular velocity and
/// com velocity); the ABA outputs the world angular acceleration, the world (classical)
/// acceleration of the base com and the joint accelerations. Ours: q = [base origin, quaternion
/// x y z w, joints], v = [base-frame linear velocity of the base origin, base-frame angular
/// velocity, joint rates], a = dv/dt. This class converts both ways.
class BulletMultiBody {
 public:
  explicit BulletMultiBody(const dynamics::Model& model, const MultiBodyOptions& options = {});
  ~BulletMultiBody();
  BulletMultiBody(const BulletMultiBody&) = delete;
  BulletMultiBody& operator=(const BulletMultiBody&) = delete;

  btMultiBody& multiBody() { return *mb_; }
  const btMultiBody& multiBody() const { return *mb_; }
  const dynamics::Model& model() const { return model_; }
  const MultiBodyOptions& options() const { return options_; }
  /// The Bullet link of our body `body` (0 = base).
  const BulletLink& link(int body) const { return links_[body]; }
  static constexpr int linkIndex(int body) { return body - 1; }

  /// Sets Bullet's base pose and velocities and joint positions and velocities from our
  /// (q, v) (nq, nv; the quaternion is normalised).
  void setState(const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& v);
  /// Reads Bullet's state back as our (q, v).
  void getState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const;

  /// Bullet's articulated-body forward dynamics (Featherstone ABA, no integration) at Bullet's
  /// current state, under joint torques tau_joints (nj) and gravity acting at every link com.
  /// Returns a = dv/dt (nv) in our convention. Clears the multibody's applied forces and
  /// torques before and after.
  const Eigen::VectorXd& computeAccelerations(const Eigen::Ref<const Eigen::VectorXd>& tau_joints,
                                              const Eigen::Vector3d& gravity);
  /// setState(q, v), then computeAccelerations(tau_joints, model gravity).
  const Eigen::VectorXd& forwardDynamics(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& v,
                                         const Eigen::Ref<const Eigen::VectorXd>& tau_joints);

  /// Bullet's raw ABA output of the last computeAccelerations: [world angular acceleration,
  /// world com acceleration of the base, joint accelerations] (6 + nj).
  const Eigen::VectorXd& bulletAccelerations() const { return bullet_a_; }

  /// Converts Bullet's base output (world angular acceleration, world com acceleration) at the
  /// current state into our base acceleration [d/dt v_lin, d/dt v_ang] (base frame).
  Eigen::Matrix<double, 6, 1> baseAccelerationFromBullet(
      const Eigen::Vector3d& omegadot_world, const Eigen::Vector3d& comddot_world) const;

 private:
  struct Workspace;

  dynamics::Model model_;
  MultiBodyOptions options_;
  std::vector<BulletLink> links_;
  std::unique_ptr<btMultiBody> mb_;
  std::unique_ptr<Workspace> ws_;
  Eigen::VectorXd a_;
  Eigen::VectorXd bullet_a_;
};

/// The principal-axes frame of an inertia at its com: rotation V (det +1, columns = axes) and
/// the diagonal moments, so that inertiaAtCom = V diag(moments) V^T. Raises BuildError when the
/// mass is not positive or the inertia is singular (`what` names the body in the message).
struct PrincipalInertia {
  Eigen::Matrix3d axes;
  Eigen::Vector3d moments;
};
PrincipalInertia principalInertia(const dynamics::Inertia& inertia, double min_inertia_ratio,
                                  const std::string& what);

}  // namespace passid::sim_bridge
