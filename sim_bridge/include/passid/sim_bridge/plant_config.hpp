// The plant's configuration (solver, contacts, joints, world, sensors, fall detection) and its
// loader.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "passid/config/error.hpp"
#include "passid/config/node.hpp"
#include "passid/sim_bridge/actuator_model.hpp"

namespace passid::sim_bridge {

/// A configuration that cannot be used (config::ConfigError): the message names the file, the
/// field and the value.
using config::ConfigError;

struct SolverConfig {
  int iterations = 30;          ///< PGS iterations (btMultiBodyConstraintSolver)
  double erp2 = 0.2;            ///< contact penetration correction per step
  bool split_impulse = false;   ///< Bullet's split impulse (ignored by multibody contacts)
  int friction_directions = 2;  ///< 1 or 2 friction rows per contact point
  double warm_starting_factor = 0.85;
  /// PGS stops early once no row's velocity changes by more than sqrt(this) in an iteration
  /// (Bullet's least-squares residual, [(m/s)^2]); 0 = always run every iteration.
  double residual_threshold = 0.0;
};

struct ContactConfig {
  double collision_margin = 0.002;  ///< [m] margin of the robot's boxes and cylinders
  double robot_friction = 1.0;      ///< multiplies the world object's friction (Bullet: product)
  double restitution = 0.0;
};

struct JointFriction {
  double damping = 0.0;   ///< viscous [N.m.s/rad]
  double friction = 0.0;  ///< Coulomb [N.m]
};

/// A box of the world: static when mass is 0, else a free rigid body.
struct BoxConfig {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();      ///< full sizes [m]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centre in the world [m]
  Eigen::Vector4d quaternion_xyzw{0.0, 0.0, 0.0, 1.0};
  double mass = 0.0;  ///< [kg]; 0 = static
  double friction = 0.8;
  double restitution = 0.0;
  double add_at = 0.0;  ///< [s] the box enters the world at this time (0 = from the start)
  double remove_at = std::numeric_limits<double>::infinity();  ///< [s] and leaves it at this one
};

struct GroundConfig {
  bool enabled = true;
  double height = 0.0;
  double friction = 0.8;
  double restitution = 0.0;
};

/// A 6-axis F/T sensor: it reports the contact wrench on the links of the subtree rooted at
/// `measured_subtree`, at and in the frame `frame` (a model frame).
struct ForceTorqueConfig {
  std::string name;
  std::string frame;
  std::string measured_subtree;
};

struct NoiseSpec {
  double stddev = 0.0;
  double bias = 0.0;
};

struct NoiseConfig {
  unsigned seed = 1;
  NoiseSpec joint_position, joint_velocity, joint_torque;
  NoiseSpec imu_orientation;  ///< [rad] a random small rotation
  NoiseSpec imu_angular_velocity, imu_linear_acceleration;
  NoiseSpec ft_force, ft_torque;
};

struct FallConfig {
  double base_height_min = 0.55;  ///< [m] base origin above the ground
  std::vector<std::string> allowed_ground_links;
};

struct PlantConfig {
  std::string source = "<defaults>";  ///< file it came from, for messages
  std::string robot_yaml;             ///< talos.yaml (absolute)
  std::string urdf;                   ///< talos.urdf (absolute, from talos.yaml)
  double time_step = 0.001;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  SolverConfig solver;
  ContactConfig contact;
  JointFriction joint_default{0.05, 0.0};
  bool joint_position_limits = true;  ///< mechanical stops at the URDF limits (constraints)
  ActuatorConfig actuators;           ///< command delay and torque lag (ideal by default)
  EncoderConfig encoders;             ///< position resolution, velocity source (exact by default)
  std::map<std::string, JointFriction> joint_overrides;
  GroundConfig ground;
  std::vector<BoxConfig> boxes;
  std::string imu_frame = "imu_link";
  std::vector<ForceTorqueConfig> force_torque;
  NoiseConfig noise;
  FallConfig fall;
  /// From talos.yaml: the half-sitting configuration (by joint name) and the sole frames.
  Eigen::Vector3d half_sitting_base_position = Eigen::Vector3d::Zero();
  Eigen::Vector4d half_sitting_base_quaternion_xyzw{0.0, 0.0, 0.0, 1.0};
  std::map<std::string, double> half_sitting_joints;
  std::vector<std::string> sole_frames;
};

/// Reads the plant's YAML (e.g. config/sim/talos_plant.yaml) and the robot's YAML it names, with
/// `overrides` (key.path=value relative to the file's root, config::applySets) applied first.
PlantConfig loadPlantConfig(const std::string& path,
                            const std::vector<std::string>& overrides = {});
/// Checks values that need no model (sizes, masses, times, solver figures); raises ConfigError.
void validate(const PlantConfig& config);
/// Reads one box (world.bodies, a scenario's sim.bodies); errors name the node's file and field.
BoxConfig readBox(const config::Node& node);

}  // namespace passid::sim_bridge
