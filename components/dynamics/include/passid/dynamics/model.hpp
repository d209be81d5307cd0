// The immutable free-floating robot model: bodies, revolute joints, frames and limits.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "passid/dynamics/spatial.hpp"

namespace passid::dynamics {

/// Raised when a model cannot be built (malformed URDF, missing inertia, unsupported joint).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A named frame rigidly attached to a body (every URDF link becomes one).
struct Frame {
  std::string name;
  int body = 0;   ///< index of the body it is attached to
  SE3 placement;  ///< body frame -> this frame
};

/// A free-flyer root (body 0) plus a tree of revolute joints, one body each.
/// Configuration q = [base position (3), base quaternion x y z w (4), joints (nj)];
/// velocity v = [base linear, base angular (both in the base frame), joint rates (nj)].
/// Body i >= 1 is moved by joint i - 1, whose coordinate is q[7 + i - 1] and v[6 + i - 1].
/// Fixed joints of the URDF are merged into the body they hang from.
struct Model {
  std::string name;
  int nq = 7;
  int nv = 6;
  int nj = 0;  ///< number of actuated (revolute) joints

  // Per body (size nbodies = nj + 1); body 0 is the floating base.
  std::vector<std::string> body_names;    ///< URDF link that starts each body
  std::vector<int> parent;                ///< parent body, -1 for the base
  std::vector<SE3> joint_placement;       ///< parent body frame -> joint frame at q = 0
  std::vector<Vector3> axis;              ///< unit joint axis in the body frame
  std::vector<Inertia> inertia;           ///< body inertia about the body frame's origin
  std::vector<std::vector<int>> support;  ///< bodies from the root to this one (inclusive)

  // Per actuated joint (size nj), in model order.
  std::vector<std::string> joint_names;
  Eigen::VectorXd lower_position, upper_position, velocity_limit, effort_limit;

  std::vector<Frame> frames;
  Vector3 gravity{0.0, 0.0, -9.81};
  double total_mass = 0.0;

  int nbodies() const { return nj + 1; }
  static constexpr int idx_v(int body) { return 6 + body - 1; }
  static constexpr int idx_q(int body) { return 7 + body - 1; }

  std::optional<int> frameId(std::string_view frame_name) const;
  std::optional<int> jointId(std::string_view joint_name) const;
  /// Like frameId, but raises ModelError naming the missing frame.
  int requireFrame(std::string_view frame_name) const;
};

}  // namespace passid::dynamics
