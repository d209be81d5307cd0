// Shared fixtures for the dynamics tests: the TALOS model and seeded random states.
#pragma once

#include <random>
#include <string>

#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/urdf_loader.hpp"

namespace passid::dynamics::testing {

inline std::string talosUrdfPath() {
  return std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf";
}

inline const Model& talos() {
  static const Model model = buildModelFromUrdfFile(talosUrdfPath());
  return model;
}

/// Random states: base anywhere near the origin with a random unit quaternion, joints inside
/// their limits, velocities and accelerations of order one.
class RandomState {
 public:
  explicit RandomState(const Model& model, unsigned seed = 7) : model_(model), rng_(seed) {}

  Eigen::VectorXd q() {
    Eigen::VectorXd q(model_.nq);
    for (int i = 0; i < 3; ++i) q[i] = uniform(-1.0, 1.0);
    Eigen::Vector4d quat;
    for (int i = 0; i < 4; ++i) quat[i] = normal();
    q.segment<4>(3) = quat.normalized();
    for (int j = 0; j < model_.nj; ++j) {
      const double lo = std::max(model_.lower_position[j], -3.0);
      const double hi = std::min(model_.upper_position[j], 3.0);
      q[7 + j] = uniform(lo, hi);
    }
    return q;
  }
  Eigen::VectorXd v(double scale = 1.0) {
    Eigen::VectorXd v(model_.nv);
    for (int i = 0; i < model_.nv; ++i) v[i] = scale * normal();
    return v;
  }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(rng_); }

 private:
  const Model& model_;
  std::mt19937 rng_;
};

/// Relative distance of two vectors or matrices, scaled by max(1, |b|).
template <typename A, typename B>
double relativeError(const A& a, const B& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

}  // namespace passid::dynamics::testing
