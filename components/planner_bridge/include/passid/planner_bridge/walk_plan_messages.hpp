// WalkPlanRequest messages (idl/WalkPlan.idl) <-> WalkPlan: an outside planner's walk.
#pragma once

#include <cstddef>
#include <string>

#include "passid/dynamics/spatial.hpp"
#include "passid/planning/walk_plan.hpp"
#include "passid_msgs/WalkPlan.h"

namespace passid::planner_bridge {

/// The IDL bounds of WalkPlanRequest (fastddsgen does not enforce them: checked on receipt).
inline constexpr std::size_t kMaxPlannedSteps = 64;
inline constexpr std::size_t kMaxComSamples = 4096;

/// The plan of a request. Each step's `from` is where the same foot stood before it: the previous
/// step of that side, at first `left0`/`right0` (the soles at the robot's initial configuration);
/// the CoM samples (k dt, from t = 0) are copied and t_end is the last sample's time. Returns ""
/// or why the request is malformed, naming the field and the value: a count out of its bounds
/// (1..64 steps, 2..4096 CoM samples), dt not > 0, a side other than 0/1, a non-finite number,
/// an orientation that is not a unit quaternion (within 1e-6; it is normalised), CoM samples that
/// end before the last landing. Times in order and reachability are validateWalkPlan's.
std::string walkPlanFromMessage(const msg::WalkPlanRequest& request, const dynamics::SE3& left0,
                                const dynamics::SE3& right0, planning::WalkPlan& plan);

/// The request of a plan (for outside planners and tests): its steps and its first `samples` CoM
/// samples (0: all). Throws std::length_error beyond the bounds above.
msg::WalkPlanRequest walkPlanToMessage(const planning::WalkPlan& plan, unsigned plan_id,
                                       std::size_t samples = 0);

}  // namespace passid::planner_bridge
