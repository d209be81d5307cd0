// The posture task's reference along a walk: whole-body inverse kinematics of the plan.
#pragma once

#include <Eigen/Core>
#include <string>

#include "passid/dynamics/model.hpp"
#include "passid/planning/walk_plan.hpp"
#include "passid/planning/walk_timeline.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid::planning {

/// Appends posture segments that follow the walk (planner.walk.posture: plan; README.md, "The
/// posture follows the walk"): every settings.com_segment, the configuration whose CoM and
/// soles are the timeline's CoM and sole references at that time, the base orientation and
/// every other joint staying at q0's, solved for the base position and the joints of the two
/// legs (Newton on the 15 x 15 system CoM + both soles); velocity and acceleration by central
/// differences over plan.dt; quintic Hermite pieces between the knots (C2). Call after
/// appendWalkTimeline (it reads the references it wrote). Throws std::invalid_argument naming
/// the time and residual when the plan is out of the legs' reach, or the time, the joint, its
/// value and limits when a knot needs a leg joint beyond its limits.
void appendWalkPosture(const WalkSettings& settings, const WalkPlan& plan,
                       const dynamics::Model& model, const Eigen::VectorXd& q0,
                       const SoleFrames& frames, const std::string& posture_task,
                       wbc::ReferenceTimeline& timeline);

}  // namespace passid::planning
