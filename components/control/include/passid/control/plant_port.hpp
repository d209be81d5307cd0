// The plant as the control cycle sees it (ros2_control's hardware interface): read the state, write
// the torque.
#pragma once

#include <Eigen/Core>
#include <array>

#include "passid/dynamics/spatial.hpp"
#include "passid/estimation/base_estimator.hpp"
#include "passid/wbc/controller.hpp"

namespace passid::control {

/// One cycle's state as the controller reads it.
struct PlantState {
  static constexpr int kMaxWrenches = 8;
  double t = 0.0;  ///< [s] the plant's (simulation) clock
  /// nq, nv: the joints from the encoders; the base pose and twist from the plant's ground truth
  /// when the port has it (NaN otherwise). With `state_source: estimator` the cycle replaces the
  /// base part by the estimate before anything reads it.
  Eigen::VectorXd q, v;
  estimation::ImuReading imu;
  /// The F/T readings [force; torque] in their sensor frames, in robot_description's order.
  std::array<dynamics::Vector6, kMaxWrenches> wrenches{};
  int n_wrenches = 0;
  /// nj (sized by the cycle): the joint torque sensors, the torque applied over the plant's last
  /// step, valid when `has_torque` is set by the port; without it the controller books its
  /// commands as delivered.
  Eigen::VectorXd tau_measured;
  bool has_torque = false;
  bool valid = true;  ///< false: the port got no usable state (the cycle holds the last torque)
};

/// The plant behind the control cycle. read() fills the state of this cycle (sized by the
/// cycle), write() sends the torque the cycle computed for it. Neither may allocate.
class PlantPort {
 public:
  virtual ~PlantPort() = default;
  virtual void read(PlantState& state) = 0;
  virtual void write(const wbc::ControllerOutput& output) = 0;
};

}  // namespace passid::control
