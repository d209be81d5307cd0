// planner.walk -> WalkSettings; a WalkPlan -> CoM and sole segments and the contact schedule.
#include "passid/planning/walk_timeline.hpp"

#include <cmath>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/data.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/planning/terrain_map.hpp"

namespace passid::planning {
namespace {

Eigen::Matrix<double, 6, 1> soleVector(const dynamics::SE3& X, const Eigen::Matrix3d& base) {
  Eigen::Matrix<double, 6, 1> v;
  v << X.p, dynamics::log3(base.transpose() * X.R);
  return v;
}

}  // namespace

WalkSettings parseWalkSettings(const scenario::Scenario& s) {
  if (!s.walk) throw scenario::ScenarioError(s.file + ": planner.walk: missing or not a map");
  return *s.walk;
}

SoleFrames soleFrames(const scenario::Scenario& s, const WalkSettings& w,
                      const dynamics::Model& model) {
  SoleFrames f;
  for (const config::Node& c : s.controller["contacts"].items()) {
    const std::string name = c["name"].text();
    if (name != w.left_contact && name != w.right_contact) continue;
    const auto id = model.frameId(c["frame"].text());
    if (!id)
      throw scenario::ScenarioError(s.controller_source + ": contacts." + name +
                                    ".frame: no frame '" + c["frame"].text() + "'");
    (name == w.left_contact ? f.left : f.right) = *id;
  }
  if (f.left < 0 || f.right < 0)
    throw scenario::ScenarioError(s.file +
                                  ": planner.walk.contacts: the controller has no contact '" +
                                  (f.left < 0 ? w.left_contact : w.right_contact) + "'");
  return f;
}

SupportQuery scenarioSupport(const scenario::Scenario& s, const WalkSettings& w) {
  const config::Node node = s.planner["terrain"];
  if (!node.defined()) return flatGround();
  const TerrainSettings settings = parseTerrainSettings(node, s.dir);
  const auto map = std::make_shared<const TerrainMap>(TerrainMap::build(settings, s.bodies));
  const Eigen::Vector2d half(w.sole_half_size.x() + w.edge_clearance, w.sole_half_size.y());
  return [map, half](const Eigen::Vector2d& xy, double yaw, double& h, Eigen::Vector3d& n) {
    TerrainMap::Support support;
    if (!map->supportAt(xy.x(), xy.y(), yaw, half.x(), half.y(), support) || !support.flat)
      return false;
    h = support.height;
    n = support.normal;
    return true;
  };
}

WalkPlan planScenarioWalk(const scenario::Scenario& s, const WalkSettings& w,
                          const dynamics::Model& model, const Eigen::VectorXd& q0,
                          const SupportQuery& support) {
  const SoleFrames frames = soleFrames(s, w, model);
  dynamics::Data data(model);
  dynamics::forwardKinematics(model, data, q0);
  const dynamics::SE3 left0 = dynamics::framePlacement(model, data, frames.left);
  const dynamics::SE3 right0 = dynamics::framePlacement(model, data, frames.right);
  const Eigen::Vector3d com0 = dynamics::centerOfMass(model, data);
  WalkPlan plan;
  try {
    plan = planWalk(w, planFootsteps(w, left0, right0, support), left0, right0, com0);
  } catch (const std::invalid_argument& e) {
    throw scenario::ScenarioError(s.file + ": planner.walk." + e.what());
  }
  const std::string bad = validateWalkPlan(w, plan);
  if (!bad.empty())
    throw scenario::ScenarioError(s.file + ": planner.walk: the plan is not walkable: " + bad);
  return plan;
}

ComKnots comKnots(const WalkSettings& w, const WalkPlan& plan) {
  ComKnots k;
  k.every = static_cast<std::size_t>(std::lround(w.com_segment / plan.dt));
  k.last = std::min(plan.com.size() - 1,
                    static_cast<std::size_t>(std::ceil(plan.t_end / plan.dt)) + k.every);
  return k;
}

void appendWalkTimeline(const WalkSettings& w, const WalkPlan& plan,
                        wbc::ReferenceTimeline& timeline) {
  // CoM: Hermite pieces through the samples, exact at the knots (C2).
  const auto [every, last] = comKnots(w, plan);
  for (std::size_t k = 0; k < last; k += every) {
    const std::size_t e = std::min(last, k + every);
    timeline.add(wbc::hermiteQuintic(
        w.com_task, static_cast<double>(k) * plan.dt, static_cast<double>(e) * plan.dt, plan.com[k],
        plan.com_vel[k], plan.com_acc[k], plan.com[e], plan.com_vel[e], plan.com_acc[e]));
  }
  // Soles: constant at the start, then the swings.
  const std::string* task[2] = {&w.left_task, &w.right_task};
  const std::string* contact[2] = {&w.left_contact, &w.right_contact};
  const dynamics::SE3 start[2] = {plan.left0, plan.right0};
  for (int side = 0; side < 2; ++side) {
    wbc::TaskSegment c = wbc::constant(*task[side], 0.0, soleVector(start[side], start[side].R));
    c.base_rotation = Eigen::Quaterniond(start[side].R);
    timeline.add(c);
  }
  using V6 = Eigen::Matrix<double, 6, 1>;
  const V6 zero = V6::Zero();
  for (const Footstep& st : plan.steps) {
    dynamics::SE3 goal = st.to;
    goal.p.z() -= w.touchdown_depth;
    const Eigen::Matrix3d& base = goal.R;
    const V6 a = soleVector(st.from, base), b = soleVector(goal, base);
    const double T = st.t_land - st.t_lift, tm = st.t_lift + 0.5 * T;
    // the whole-swing min-jerk at mid-time: x_m = (a + b) / 2, v_m = 15/8 (b - a) / T, acc 0
    V6 xm = 0.5 * (a + b), vm = 1.875 * (b - a) / T;
    const double apex = std::max(st.from.p.z(), st.to.p.z()) + w.step_height;
    xm[2] = apex;
    vm[2] = 0.0;
    wbc::TaskSegment up =
        wbc::hermiteQuintic(*task[st.side], st.t_lift, tm, a, zero, zero, xm, vm, zero);
    wbc::TaskSegment down =
        wbc::hermiteQuintic(*task[st.side], tm, st.t_land, xm, vm, zero, b, zero, zero);
    up.base_rotation = down.base_rotation = Eigen::Quaterniond(base);
    // before the lift the task holds the foot where it stands
    wbc::TaskSegment hold = wbc::constant(*task[st.side], st.t_lift - w.release_duration,
                                          soleVector(st.from, st.from.R));
    hold.base_rotation = Eigen::Quaterniond(st.from.R);
    timeline.add(hold);
    timeline.add(up);
    timeline.add(down);
    using E = wbc::TimelineEvent;
    timeline.add(
        E{st.t_lift - w.release_duration, E::RemoveContact, *contact[st.side], w.release_duration});
    timeline.add(E{st.t_lift - w.release_duration, E::ActivateTask, *task[st.side], 0.0});
    timeline.add(E{st.t_land, E::AddContact, *contact[st.side], 0.0});
    timeline.add(E{st.t_land, E::DeactivateTask, *task[st.side], 0.0});
  }
}

}  // namespace passid::planning
