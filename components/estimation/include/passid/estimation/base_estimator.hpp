// BaseEstimator: the floating base's pose and twist from the IMU, the joint encoders and the
// feet F/T sensors (a complementary filter of leg kinematics and the accelerometer).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"
#include "passid/dynamics/spatial.hpp"
#include "passid/estimation/estimator_settings.hpp"

namespace passid::estimation {

/// What the IMU reports (the plant's SensorReadings, RobotState's imu_* fields).
struct ImuReading {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< imu frame -> world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< gyro, imu axes [rad/s]
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();    ///< specific force, imu axes
};

/// The base estimator (components/estimation/README.md gives the equations). Orientation and
/// angular velocity come from the IMU moved to the base through the joint encoders; the IMU
/// point's position and velocity are two complementary filters each: the accelerometer
/// integrated above the crossover, the legs in contact (stance feet fixed at their anchors)
/// below it. Allocation-free after construction.
class BaseEstimator {
 public:
  /// `sensors`: the names of the F/T sensors in the order of the wrenches update() gets.
  /// Throws (std::runtime_error; dynamics::ModelError for a frame) naming a frame or a sensor
  /// the robot does not have.
  BaseEstimator(const dynamics::Model& model, EstimatorSettings settings,
                const std::vector<std::string>& sensors);

  /// Starts at configuration q0 (nq; the plant's half-sitting): the IMU point where q0 puts
  /// it, at rest, every foot in contact at its q0 placement.
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q0);

  /// One state: reads the joints of q (nq) and v (nv), writes the base part (q[0..6],
  /// v[0..5]: position, quaternion xyzw, base-frame linear and angular velocity). `wrenches`
  /// are the F/T readings [force; torque] in their sensor frames, in the constructor's order.
  /// Returns false (and writes NaN) when an input is not finite; never allocates.
  bool update(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v,
              const ImuReading& imu, const dynamics::Vector6* wrenches, int n_wrenches);

  /// Feet in contact after the last update (hysteresis on the normal force).
  bool inContact(std::size_t foot) const { return feet_[foot].contact; }
  int contactCount() const;
  /// [s] time since the last update with a foot in contact (0 while supported): the estimate
  /// integrates the accelerometer alone meanwhile and drifts.
  double unsupportedTime() const { return unsupported_time_; }

 private:
  struct Foot {
    int frame = -1, sensor = -1;
    bool contact = false;
    double contact_time = 0.0;                         ///< [s] since the touch-down
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  ///< world position of the sole (fixed)
    Eigen::Vector3d r = Eigen::Vector3d::Zero();       ///< sole - imu, world axes (this state)
    Eigen::Vector3d rdot = Eigen::Vector3d::Zero();    ///< its rate from the joints only
  };
  /// Kinematics with the base at the origin, at rest: base->imu, base->soles and their rates.
  bool settled(const Foot& f) const;
  void relativeKinematics(const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v);

  const dynamics::Model& model_;
  EstimatorSettings settings_;
  dynamics::Data data_;
  int imu_frame_ = -1;
  std::vector<Foot> feet_;
  Eigen::VectorXd q_rel_, v_rel_;  ///< nq, nv: the joints with the base at the origin, at rest
  dynamics::SE3 bMi_;              ///< base -> imu
  Eigen::Vector3d imu_rate_rel_ = Eigen::Vector3d::Zero();   ///< imu origin rate, base axes
  Eigen::Vector3d imu_omega_rel_ = Eigen::Vector3d::Zero();  ///< imu angular rate, base axes
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();  ///< imu point
  double t_last_ = 0.0;
  bool started_ = false;
  double unsupported_time_ = 0.0;
};

}  // namespace passid::estimation
