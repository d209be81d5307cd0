// planScenario: the script planned once, the walk's tank designed from that plan.
#include "passid/planning/scenario_plan.hpp"

#include "passid/planning/walk_timeline.hpp"

namespace passid::planning {

std::optional<wbc::TankBudget> walkTankBudget(const scenario::Scenario& s, const WalkPlan& plan,
                                              const wbc::ReferenceTimeline& timeline,
                                              const dynamics::Model& model, TankDesign* design) {
  if (!s.walk || !s.walk->tank_design.enabled) return std::nullopt;
  const TankDesign d = designWalkTank(plan, *s.walk, model, soleFrames(s, *s.walk, model), timeline,
                                      s.script.posture_task);
  if (design) *design = d;
  return wbc::TankBudget{d.e_max, d.e_init, d.p_low};
}

ScenarioPlan planScenario(const scenario::Scenario& s, const dynamics::Model& model,
                          const Eigen::VectorXd& q0, unsigned plan_id) {
  ScenarioPlan out;
  out.plan.id = plan_id;
  out.info = buildScriptedTimeline(s, model, q0, out.plan.timeline);
  if (out.info.walk) {
    TankDesign d;
    out.plan.tank = walkTankBudget(s, out.info.walk_plan, out.plan.timeline, model, &d);
    if (out.plan.tank) out.tank_design = d;
  }
  return out;
}

}  // namespace passid::planning
