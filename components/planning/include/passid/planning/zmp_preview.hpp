// ZMP preview control on the cart-table (linear inverted pendulum) model: CoM from a ZMP reference.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "passid/scenario/walk_settings.hpp"

namespace passid::planning {

/// Kajita et al. 2003, "Biped walking pattern generation by using preview control of ZMP": per
/// horizontal axis the state x = [c, cdot, cddot] with jerk input u, sampled at dt,
///   x(k+1) = A x(k) + B u(k),  p(k) = C x(k) = c - (z_c / g) cddot,
/// and u(k) = -K x(k) + sum_{j=1..N} f_j p_ref(k+j) minimising sum Q (p - p_ref)^2 + R u^2
/// (the Riccati gains of the LQ tracking problem with preview, N = horizon / dt).
using scenario::PreviewSettings;  // planner.walk.preview (scenario/walk_settings.hpp)

/// CoM samples (every dt) and the ZMP of the model.
struct CartTrajectory {
  std::vector<Eigen::Vector2d> pos, vel, acc, zmp;
};

class ZmpPreview {
 public:
  /// Solves the discrete Riccati equation and the preview gains; throws std::invalid_argument
  /// naming a non-positive or non-finite setting.
  explicit ZmpPreview(const PreviewSettings& settings);

  /// The CoM starting at rest at com0 that tracks zmp_ref (one sample per dt; beyond its end the
  /// last value is previewed). Output has zmp_ref.size() samples (sample k at time k dt).
  CartTrajectory run(const std::vector<Eigen::Vector2d>& zmp_ref,
                     const Eigen::Vector2d& com0) const;

  const PreviewSettings& settings() const { return settings_; }
  const Eigen::RowVector3d& feedbackGain() const { return K_; }
  const Eigen::VectorXd& previewGains() const { return f_; }

 private:
  PreviewSettings settings_;
  Eigen::Matrix3d A_;
  Eigen::Vector3d B_;
  Eigen::RowVector3d C_, K_;
  Eigen::VectorXd f_;
};

}  // namespace passid::planning
