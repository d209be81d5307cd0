// The DDS-free Bullet plant of TALOS: torque-driven multibody, colliders, world, sensors, falls.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"
#include "passid/sim_bridge/multibody_builder.hpp"
#include "passid/sim_bridge/plant_config.hpp"

namespace passid::sim_bridge {

using Vector6 = Eigen::Matrix<double, 6, 1>;

/// What the plant's sensors report after a step (noise and bias applied when configured).
struct SensorReadings {
  double time = 0.0;
  Eigen::VectorXd joint_position, joint_velocity;  ///< nj
  Eigen::VectorXd joint_torque;                    ///< nj, the motor torque after saturation
  /// One wrench [force; torque] per configured F/T sensor, at and in its frame: the contact
  /// wrench the environment exerts on the sensor's measured subtree.
  std::vector<Vector6> force_torque;
  Eigen::Quaterniond imu_orientation = Eigen::Quaterniond::Identity();  ///< imu frame -> world
  Eigen::Vector3d imu_angular_velocity = Eigen::Vector3d::Zero();       ///< imu axes [rad/s]
  Eigen::Vector3d imu_linear_acceleration = Eigen::Vector3d::Zero();  ///< specific force, imu axes
};

/// The event raised once when the robot falls (latched until reset()).
struct FallEvent {
  double time = 0.0;
  std::string reason;
};

/// Pose and velocity of a world body (world frame).
struct WorldBodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

/// TALOS in a btMultiBodyDynamicsWorld stepped at a fixed time step under joint torques.
class Plant {
 public:
  /// Builds the robot from config.urdf, its colliders, the world; then reset().
  explicit Plant(PlantConfig config);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  const PlantConfig& config() const { return config_; }
  const dynamics::Model& model() const { return model_; }
  double time() const { return time_; }
  double timeStep() const { return config_.time_step; }

  /// One fixed step under the joint torques tau (nj), saturated at the effort limits; world
  /// edits due at the current time happen first.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau);
  /// Half-sitting with both soles on the ground, zero velocity, time 0, the world as
  /// configured, no fall.
  void reset();
  /// Places the robot at (q, v) (our convention); contacts are forgotten.
  void setState(const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& v);

  /// Ground truth: q = [base position, quaternion xyzw, joints], v = [base-frame linear and
  /// angular velocity, joint rates].
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  /// The reset configuration: talos.yaml's half-sitting, the lowest sole on the ground.
  const Eigen::VectorXd& halfSitting() const { return q_half_sitting_; }
  const SensorReadings& sensors() const { return readings_; }
  /// The F/T sensor index of `name` (as in the config); raises std::invalid_argument.
  int forceTorqueIndex(const std::string& name) const;
  /// Exact (noise-free) F/T wrench of sensor i, in its frame.
  const Vector6& forceTorqueTruth(int i) const { return ft_truth_[i]; }
  /// Total contact wrench [f; torque about the world origin] on the robot in the last step.
  const Vector6& totalContactWrench() const { return total_contact_; }
  /// Robot contact points the solver handled in the last step.
  int contactPointCount() const { return contact_points_; }
  /// Joint torques of the configured viscous damping and Coulomb friction in the last step.
  const Eigen::VectorXd& jointFrictionTorque() const { return friction_torque_; }

  /// Fall detection: set once per fall; the callback runs when it happens.
  const std::optional<FallEvent>& fallEvent() const { return fall_; }
  bool fallen() const { return fall_.has_value(); }
  void setFallCallback(std::function<void(const FallEvent&)> callback);

  /// World edits. addBody enters the box now when box.add_at <= time(), else at add_at; it
  /// leaves at box.remove_at. removeBody takes a present body out now. Unknown names and
  /// duplicates raise ConfigError.
  void addBody(const BoxConfig& box);
  void removeBody(const std::string& name);
  bool hasBody(const std::string& name) const;  ///< present in the world now
  WorldBodyState bodyState(const std::string& name) const;
  /// A force [N] at the centre of a dynamic world body, for the next step only.
  void applyBodyForce(const std::string& name, const Eigen::Vector3d& force);

  const BulletMultiBody& multiBody() const { return *robot_; }

 private:
  struct Bullet;
  struct Collider;
  struct WorldBody;

  void buildWorld();
  void buildColliders();
  void buildJointConstraints();
  void checkNames();
  void syncBullet();
  void forgetContacts();
  void updateWorldSchedule();
  void insertBody(WorldBody& body);
  void extractBody(WorldBody& body);
  WorldBody& findBody(const std::string& name, const char* what);
  const WorldBody& findBody(const std::string& name, const char* what) const;
  void readState();
  void readContacts();
  void readSensors(bool first);
  void checkFall();

  PlantConfig config_;
  dynamics::Model model_;
  dynamics::Data data_;
  std::unique_ptr<BulletMultiBody> robot_;
  std::unique_ptr<Bullet> bt_;
  std::vector<std::unique_ptr<Collider>> colliders_;
  std::vector<std::unique_ptr<WorldBody>> bodies_;

  Eigen::VectorXd q_half_sitting_;
  Eigen::VectorXd damping_, friction_;
  Eigen::VectorXd q_, v_, tau_applied_, friction_torque_;
  double time_ = 0.0;
  int imu_frame_ = -1;
  std::vector<int> ft_frames_;
  std::vector<Vector6> ft_world_;  ///< at the world origin, world axes (accumulator)
  std::vector<Vector6> ft_truth_;
  Vector6 total_contact_ = Vector6::Zero();
  int contact_points_ = 0;
  Eigen::Vector3d imu_velocity_prev_ = Eigen::Vector3d::Zero();
  SensorReadings readings_;
  std::optional<FallEvent> fall_;
  int ground_touch_frame_ =
      -1;  ///< link (frame) that touched the ground in the last step, not allowed
  std::function<void(const FallEvent&)> fall_callback_;
  struct Noise;
  std::unique_ptr<Noise> noise_;
  std::unique_ptr<ActuatorModel> actuators_;
  std::unique_ptr<EncoderModel> encoders_;
  Eigen::VectorXd command_, sensed_q_, sensed_v_;  // sanitised command; noisy joint readings
};

}  // namespace passid::sim_bridge
