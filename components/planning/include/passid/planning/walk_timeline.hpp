// A walk scenario (planner.walk) -> its plan and the controller's reference timeline.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "passid/dynamics/model.hpp"
#include "passid/planning/walk_plan.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid::planning {

/// planner.walk of the scenario (every key optional, defaults in WalkSettings); errors
/// (ScenarioError) name the file, the field and the value.
WalkSettings parseWalkSettings(const scenario::Scenario& scenario);

/// Appends the plan to the timeline: the CoM as quintic Hermite pieces every com_segment
/// through the preview samples, each sole task's reference (constant, then per swing two pieces:
/// min-jerk in x, y and orientation, z up to the apex and down to the foothold), and per step
/// the contact schedule: at t_lift - release_duration the stance contact is released (force
/// ramp to 0) and the foot task activated; at t_land the contact is added where the foot is
/// and the foot task deactivated.
void appendWalkTimeline(const WalkSettings& settings, const WalkPlan& plan,
                        wbc::ReferenceTimeline& timeline);

/// The plan's samples at the knots of the CoM's pieces: every `every` samples (com_segment /
/// dt) up to `last`, one piece past t_end (the CoM is at rest from there) or the last sample.
struct ComKnots {
  std::size_t every = 1, last = 0;
};
ComKnots comKnots(const WalkSettings& settings, const WalkPlan& plan);

/// The sole frames of the two foot contacts (from the controller section's contacts).
struct SoleFrames {
  int left = -1, right = -1;
};
SoleFrames soleFrames(const scenario::Scenario& scenario, const WalkSettings& settings,
                      const dynamics::Model& model);

/// The footholds' support: planner.terrain's OctoMap (built from the scenario's ground and
/// boxes, or loaded from its .bt file; terrain_map.hpp), or flat ground at height 0 without
/// one. A sole over a step edge (not flat) has no support.
SupportQuery scenarioSupport(const scenario::Scenario& scenario, const WalkSettings& settings);

/// The whole walk from q0: footsteps on `support`, the preview CoM, checked by
/// validateWalkPlan (ScenarioError naming planner.walk and the reason).
WalkPlan planScenarioWalk(const scenario::Scenario& scenario, const WalkSettings& settings,
                          const dynamics::Model& model, const Eigen::VectorXd& q0,
                          const SupportQuery& support);

}  // namespace passid::planning
