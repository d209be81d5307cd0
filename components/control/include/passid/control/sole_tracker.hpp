// The soles of the two foot contacts and their references, for telemetry (allocation-free).
#pragma once

#include <Eigen/Core>
#include <array>

#include "passid/scenario/walk_settings.hpp"
#include "passid/wbc/controller.hpp"

namespace passid::control {

/// The soles of the foot contacts (planner.walk.contacts, left_foot/right_foot by default) and
/// their references, resolved once: in a walk the foot tasks' trajectories (which the plan
/// writes every cycle, active or not), otherwise the contacts' hold.
class SoleTracker {
 public:
  SoleTracker(wbc::Controller& controller, const scenario::WalkSettings& names, bool walk);
  /// After Controller::step (its kinematics): world positions, NaN for a missing contact.
  void read(const wbc::Controller& controller, std::array<Eigen::Vector3d, 2>& position,
            std::array<Eigen::Vector3d, 2>& reference) const;

 private:
  std::array<int, 2> frame_{-1, -1};
  std::array<const wbc::SE3Task*, 2> reference_{nullptr, nullptr};
};

}  // namespace passid::control
