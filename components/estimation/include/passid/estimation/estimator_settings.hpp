// The base estimator's settings: the IMU frame, the feet (F/T sensor, sole frame), contact
// hysteresis and the complementary filter's crossovers, read from the controller file.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "passid/config/node.hpp"

namespace passid::estimation {

/// A foot the estimator can stand on: its F/T sensor (by the plant's name) and its sole frame.
struct FootSettings {
  std::string sensor;  ///< F/T sensor name (robot_description's force_torque)
  std::string frame;   ///< the sole frame the sensor's wrench is expressed in
};

struct EstimatorSettings {
  std::string imu_frame = "imu_link";
  std::vector<FootSettings> feet = {{"left_ankle", "left_sole_link"},
                                    {"right_ankle", "right_sole_link"}};
  /// [N] a foot is in contact once its normal force exceeds `contact_force_on`, and leaves it
  /// when the force drops below `contact_force_off` (hysteresis, 0 < off < on).
  double contact_force_on = 60.0, contact_force_off = 30.0;
  /// [s] after a touch-down the foot's anchor is refined toward where the estimate puts the
  /// sole (an exponential average of time constant settle/10): the sole settling flat and the
  /// attitude noise of one sample are not frozen into it. Meanwhile the feet that have settled
  /// carry the estimate alone.
  double anchor_settle_time = 0.1;
  /// [Hz] crossover of the complementary filters: below it the leg kinematics rule, above it
  /// the integrated accelerometer.
  double velocity_crossover = 5.0, position_crossover = 1.0;
  /// [s] a step longer than this is a hole in the state stream (the controller did not run):
  /// the accelerometer's one sample is not integrated over it (a 200 ms hole put the base
  /// centimetres off); the legs' measurement, when a foot is in contact, is taken whole.
  double stream_gap = 0.02;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< world [m/s^2]

  /// The controller file's `estimator` section (absent: these defaults); bad values raise
  /// config::ConfigError naming the file and the field.
  static EstimatorSettings fromConfig(const config::Node& section);
};

}  // namespace passid::estimation
