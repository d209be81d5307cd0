// Builds the reference timeline of a scripted scenario (planner.timeline) from its YAML phases.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "passid/dynamics/model.hpp"
#include "passid/planning/walk_plan.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid::planning {

/// A constant stretch of the desired normal force [t_start, t_end] (for the analysis).
struct ForcePlateau {
  double t_start = 0.0, t_end = 0.0, force = 0.0;
};

/// What the planner section names and what the script amounts to. A walk (planner.walk) has
/// no tool, hand or force task (those names are empty) and carries its plan.
struct ScriptInfo {
  std::string tool_frame, hand_task, contact, force_task, target_body, posture_task;
  bool walk = false;
  WalkSettings walk_settings;
  WalkPlan walk_plan;
  std::vector<ForcePlateau> plateaus;  ///< nonzero force plateaus, in time order
  double contact_time = -1.0;          ///< first add_contact of `contact`
};

/// Reads the planner section (see components/planning/README.md for the phases) and
/// fills `timeline` (cleared first). A walk (planner.walk): its plan (walk_timeline.hpp) on the
/// terrain of planner.terrain (flat ground without one). A script (planner.timeline): min-jerk hand
/// and posture moves that start from the previous phase's goal (at first: the references at q0),
/// linear force ramps from the previous force, and the events. Errors (ScenarioError) name the
/// file, phase and field.
ScriptInfo buildScriptedTimeline(const scenario::Scenario& scenario, const dynamics::Model& model,
                                 const Eigen::VectorXd& q0, wbc::ReferenceTimeline& timeline);

/// Damped least-squares inverse kinematics of `frame` to `goal` moving only `joints` (model
/// joint indices, kept within their limits) from q_start; the final pose error norm in
/// *residual.
Eigen::VectorXd solveFrameIk(const dynamics::Model& model, const Eigen::VectorXd& q_start,
                             int frame, const dynamics::SE3& goal, const std::vector<int>& joints,
                             double* residual = nullptr);

/// The rotation closest to `R` (smallest angle) whose z axis is `axis` (unit, world).
Eigen::Matrix3d aligned(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis);

}  // namespace passid::planning
