// The planner's entry point: a scenario's plan (its timeline and, for a designed walk, its tank
// budget).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "passid/dynamics/model.hpp"
#include "passid/planning/scripted_timeline.hpp"
#include "passid/planning/tank_design.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/wbc/plan.hpp"

namespace passid::planning {

/// What planning a scenario gives: the plan the controller executes and what the analysis
/// needs of the script.
struct ScenarioPlan {
  ScriptInfo info;
  wbc::Plan plan;                         ///< the timeline; a designed walk's tank budget
  std::optional<TankDesign> tank_design;  ///< the figures behind plan.tank
};

/// The tank budget of a walk's plan when the scenario's planner.walk.tank_design is enabled
/// (designWalkTank on the plan's footsteps, CoM and, with a joint friction, the posture of
/// `timeline`; its figures into *design when given), else none: the controller keeps its
/// configured tank (the stated default, external walks too).
std::optional<wbc::TankBudget> walkTankBudget(const scenario::Scenario& scenario,
                                              const WalkPlan& plan,
                                              const wbc::ReferenceTimeline& timeline,
                                              const dynamics::Model& model,
                                              TankDesign* design = nullptr);

/// Plans the scenario from q0 (buildScriptedTimeline) with its tank budget (walkTankBudget);
/// the plan is numbered plan_id. Errors: scenario::ScenarioError naming the field.
ScenarioPlan planScenario(const scenario::Scenario& scenario, const dynamics::Model& model,
                          const Eigen::VectorXd& q0, unsigned plan_id = 1);

}  // namespace passid::planning
