// The plant's actuators and encoders: command delay, first-order torque lag, quantised and
// differentiated readings.
#pragma once

#include <Eigen/Core>

namespace passid::sim_bridge {

/// actuators (plant file): how the commanded joint torque reaches the joint.
struct ActuatorConfig {
  int delay_steps = 0;         ///< whole plant steps between a command and its application
  double time_constant = 0.0;  ///< [s] first-order lag of the produced torque (0: at once)
};

/// encoders (plant file): what the joint sensors report.
struct EncoderConfig {
  double counts_per_revolution = 0.0;    ///< 0: exact positions; else multiples of 2 pi / counts
  bool differentiated_velocity = false;  ///< velocity from the measured positions, not the plant
  double velocity_cutoff = 0.0;          ///< [Hz] first-order low-pass of that difference (0: none)
};

/// Per joint: the command delayed by delay_steps, then a first-order lag discretised exactly
/// over the step (zero-order hold): y += (1 - exp(-dt / T)) (u - y). Preallocated; step() does
/// not allocate.
class ActuatorModel {
 public:
  ActuatorModel(int nj, const ActuatorConfig& config, double dt);
  /// Nothing in flight: the delay line and the lag at 0.
  void reset();
  /// The torque the motors produce this step for `command` (before their torque limit).
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& command);

 private:
  Eigen::MatrixXd line_;  // nj x (delay_steps + 1), a ring
  int head_ = 0;
  double gain_ = 1.0;  // 1 - exp(-dt / T)
  Eigen::VectorXd out_;
};

/// Joint positions quantised to the encoder's resolution; velocity either the plant's or the
/// difference of consecutive measured positions over dt, low-passed (first order, exact
/// discretisation at the cutoff). Preallocated; measure() does not allocate.
class EncoderModel {
 public:
  EncoderModel(int nj, const EncoderConfig& config, double dt);
  /// At rest at q (after a reset of the plant): the next difference starts from q.
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// Measured positions (quantised q) and velocities (v, or the filtered difference).
  void measure(const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> q_measured,
               Eigen::Ref<Eigen::VectorXd> v_measured);
  double resolution() const { return resolution_; }  ///< [rad], 0 when exact

 private:
  double quantise(double x) const;
  EncoderConfig config_;
  double dt_, resolution_ = 0.0, filter_ = 1.0;
  Eigen::VectorXd q_prev_, v_filtered_;
};

}  // namespace passid::sim_bridge
