// planner.walk -> WalkSettings; a WalkPlan -> CoM and sole segments and the contact schedule.
#include "passid/planning/walk_timeline.hpp"

#include <cmath>
#include <set>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/data.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/planning/terrain_map.hpp"

namespace passid::planning {
namespace {

class WalkNode {
 public:
  WalkNode(const scenario::Scenario& s, YAML::Node node, std::string prefix = "planner.walk.")
      : file_(s.file), node_(std::move(node)), prefix_(std::move(prefix)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw scenario::ScenarioError(file_ + ": " + prefix_ + key + ": " + what);
  }
  void number(const std::string& key, double& x, bool positive = true) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) return;
    if (const std::string e = scenario::readFiniteNumber(n, &x); !e.empty()) fail(key, e);
    if (positive && !(x > 0.0)) fail(key, "value " + YAML::Dump(n) + " must be > 0");
    if (!positive && x < 0.0) fail(key, "value " + YAML::Dump(n) + " must be >= 0");
  }
  void flag(const std::string& key, bool& x) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) return;
    try {
      x = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "'" + YAML::Dump(n) + "' is not true or false");
    }
  }
  void text(const std::string& key, std::string& x) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) return;
    if (!n.IsScalar()) fail(key, "not a word");
    x = n.as<std::string>();
  }
  YAML::Node child(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }
  void rejectUnknown() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_.count(k)) fail(k, "unknown key");
    }
  }

 private:
  const std::string& file_;
  YAML::Node node_;
  std::string prefix_;
  std::set<std::string> used_;
};

Eigen::Matrix<double, 6, 1> soleVector(const dynamics::SE3& X, const Eigen::Matrix3d& base) {
  Eigen::Matrix<double, 6, 1> v;
  v << X.p, dynamics::log3(base.transpose() * X.R);
  return v;
}

}  // namespace

WalkSettings parseWalkSettings(const scenario::Scenario& s) {
  WalkSettings w;
  const YAML::Node node = s.planner["walk"];
  if (!node || !node.IsMap()) throw scenario::ScenarioError(s.file + ": planner.walk: missing or not a map");
  WalkNode n(s, node);
  n.number("distance", w.distance);
  n.number("step_length", w.step_length);
  n.number("first_step", w.first_step);
  n.number("last_step", w.last_step);
  std::string first = "right";
  n.text("first_foot", first);
  if (first != "right" && first != "left")
    n.fail("first_foot", "'" + first + "' is not right or left");
  w.right_first = first == "right";
  n.number("start_time", w.start_time, false);
  n.number("first_shift", w.first_shift);
  n.number("single_support", w.single_support);
  n.number("double_support", w.double_support);
  n.number("final_shift", w.final_shift);
  n.number("release_duration", w.release_duration);
  n.number("step_height", w.step_height, false);
  n.number("touchdown_depth", w.touchdown_depth, false);
  n.number("com_segment", w.com_segment);
  n.number("edge_clearance", w.edge_clearance, false);
  n.number("max_adjust", w.max_adjust, false);
  if (const YAML::Node z = n.child("zmp_offset")) {
    if (!z.IsSequence() || z.size() != 2) n.fail("zmp_offset", "needs [x, y] in the sole frame");
    for (int i = 0; i < 2; ++i)
      if (const std::string e = scenario::readFiniteNumber(z[i], &w.zmp_offset[i]); !e.empty())
        n.fail("zmp_offset[" + std::to_string(i) + "]", e);
  }
  if (const YAML::Node p = n.child("preview")) {
    WalkNode pn(s, p, "planner.walk.preview.");
    pn.number("dt", w.preview.dt);
    pn.number("horizon", w.preview.horizon);
    pn.number("q_zmp", w.preview.q_zmp);
    pn.number("r_jerk", w.preview.r_jerk);
    pn.rejectUnknown();
  }
  if (const YAML::Node c = n.child("contacts")) {
    WalkNode cn(s, c, "planner.walk.contacts.");
    cn.text("left", w.left_contact);
    cn.text("right", w.right_contact);
    cn.rejectUnknown();
  }
  if (const YAML::Node c = n.child("foot_tasks")) {
    WalkNode cn(s, c, "planner.walk.foot_tasks.");
    cn.text("left", w.left_task);
    cn.text("right", w.right_task);
    cn.rejectUnknown();
  }
  n.text("com_task", w.com_task);
  if (const YAML::Node t = n.child("tank_design")) {
    WalkNode tn(s, t, "planner.walk.tank_design.");
    tn.flag("enabled", w.tank_design.enabled);
    tn.number("energy_margin", w.tank_design.energy_margin);
    tn.number("power_margin", w.tank_design.power_margin);
    tn.rejectUnknown();
  }
  if (const YAML::Node l = n.child("limits")) {
    WalkNode ln(s, l, "planner.walk.limits.");
    ln.number("max_step_length", w.max_step_length);
    ln.number("max_step_height", w.max_step_height);
    ln.number("min_step_width", w.min_step_width);
    ln.number("max_com_offset", w.max_com_offset);
    ln.rejectUnknown();
  }
  n.rejectUnknown();
  const double ratio = w.com_segment / w.preview.dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-6)
    n.fail("com_segment", std::to_string(w.com_segment) + " is not a multiple of preview.dt " +
                              std::to_string(w.preview.dt));
  return w;
}

SoleFrames soleFrames(const scenario::Scenario& s, const WalkSettings& w, const dynamics::Model& model) {
  SoleFrames f;
  for (const auto& c : s.controller["contacts"]) {
    const std::string name = c["name"].as<std::string>();
    if (name != w.left_contact && name != w.right_contact) continue;
    const auto id = model.frameId(c["frame"].as<std::string>());
    if (!id)
      throw scenario::ScenarioError(s.controller_source + ": contacts." + name + ".frame: no frame '" +
                          c["frame"].as<std::string>() + "'");
    (name == w.left_contact ? f.left : f.right) = *id;
  }
  if (f.left < 0 || f.right < 0)
    throw scenario::ScenarioError(s.file + ": planner.walk.contacts: the controller has no contact '" +
                        (f.left < 0 ? w.left_contact : w.right_contact) + "'");
  return f;
}

SupportQuery scenarioSupport(const scenario::Scenario& s, const WalkSettings& w) {
  const YAML::Node node = s.planner["terrain"];
  if (!node) return flatGround();
  const TerrainSettings settings = parseTerrainSettings(node, s.file, s.dir);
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

WalkPlan planScenarioWalk(const scenario::Scenario& s, const WalkSettings& w, const dynamics::Model& model,
                          const Eigen::VectorXd& q0, const SupportQuery& support) {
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

void appendWalkTimeline(const WalkSettings& w, const WalkPlan& plan,
                        wbc::ReferenceTimeline& timeline) {
  // CoM: Hermite pieces through the samples, exact at the knots (C2).
  const auto every = static_cast<std::size_t>(std::lround(w.com_segment / plan.dt));
  const std::size_t last = std::min(
      plan.com.size() - 1, static_cast<std::size_t>(std::ceil(plan.t_end / plan.dt)) + every);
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
