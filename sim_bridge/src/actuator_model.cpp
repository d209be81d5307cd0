// ActuatorModel (delay line + exact first-order lag) and EncoderModel (quantisation, filtered
// difference).
#include "passid/sim_bridge/actuator_model.hpp"

#include <cmath>

namespace passid::sim_bridge {

ActuatorModel::ActuatorModel(int nj, const ActuatorConfig& config, double dt)
    : line_(Eigen::MatrixXd::Zero(nj, config.delay_steps + 1)),
      gain_(config.time_constant > 0.0 ? 1.0 - std::exp(-dt / config.time_constant) : 1.0),
      out_(Eigen::VectorXd::Zero(nj)) {}

void ActuatorModel::reset() {
  line_.setZero();
  out_.setZero();
  head_ = 0;
}

const Eigen::VectorXd& ActuatorModel::step(const Eigen::Ref<const Eigen::VectorXd>& command) {
  // The ring holds the last delay_steps + 1 commands; the oldest is the one applied now.
  const auto n = static_cast<int>(line_.cols());
  line_.col(head_) = command;
  head_ = (head_ + 1) % n;
  out_ += gain_ * (line_.col(head_) - out_);  // with no delay, head_ is the command itself
  return out_;
}

EncoderModel::EncoderModel(int nj, const EncoderConfig& config, double dt)
    : config_(config),
      dt_(dt),
      resolution_(config.counts_per_revolution > 0.0 ? 2.0 * M_PI / config.counts_per_revolution
                                                     : 0.0),
      filter_(config.velocity_cutoff > 0.0
                  ? 1.0 - std::exp(-2.0 * M_PI * config.velocity_cutoff * dt)
                  : 1.0),
      q_prev_(Eigen::VectorXd::Zero(nj)),
      v_filtered_(Eigen::VectorXd::Zero(nj)) {}

double EncoderModel::quantise(double x) const {
  return resolution_ > 0.0 ? resolution_ * std::round(x / resolution_) : x;
}

void EncoderModel::reset(const Eigen::Ref<const Eigen::VectorXd>& q) {
  for (Eigen::Index j = 0; j < q.size(); ++j) q_prev_[j] = quantise(q[j]);
  v_filtered_.setZero();
}

void EncoderModel::measure(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v,
                           Eigen::Ref<Eigen::VectorXd> q_measured,
                           Eigen::Ref<Eigen::VectorXd> v_measured) {
  for (Eigen::Index j = 0; j < q.size(); ++j) q_measured[j] = quantise(q[j]);
  if (config_.differentiated_velocity) {
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      const double raw = (q_measured[j] - q_prev_[j]) / dt_;
      v_filtered_[j] += filter_ * (raw - v_filtered_[j]);
    }
    v_measured = v_filtered_;
  } else {
    v_measured = v;
  }
  q_prev_ = q_measured;
}

}  // namespace passid::sim_bridge
