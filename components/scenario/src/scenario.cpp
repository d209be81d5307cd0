// Scenario file: overrides, relative paths, the controller merge and the typed sections.
#include "passid/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace passid::scenario {
namespace fs = std::filesystem;
using config::Node;

namespace {

/// parent[key], which must be there ("missing"); the parent must be a map.
Node need(const Node& parent, const std::string& key) {
  if (!parent.isMap()) parent.fail("is not a map");
  const Node n = parent[key];
  if (!n.defined()) n.fail("missing");
  return n;
}

/// A file named relative to `dir`, which must exist; its absolute path.
std::string existingPath(const Node& n, const std::string& dir) {
  const fs::path p = fs::path(dir) / n.text();
  if (!fs::exists(p)) n.fail("no file '" + p.string() + "'");
  return fs::weakly_canonical(p).string();
}

Eigen::Vector3d vec3(const Node& n) {
  if (!n.defined()) n.fail("missing");
  const std::vector<double> v = n.numbers(3);
  return {v[0], v[1], v[2]};
}

/// The keys of a walk section, read with one rule each, unknown ones refused.
class WalkNode {
 public:
  explicit WalkNode(Node node) : node_(std::move(node)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    node_.fail(key, what);
  }
  void number(const std::string& key, double& x, bool positive = true) {
    used_.insert(key);
    const Node n = node_[key];
    if (!n.defined()) return;
    x = n.number();
    if (positive && !(x > 0.0)) n.fail("value " + n.dump() + " must be > 0");
    if (!positive && x < 0.0) n.fail("value " + n.dump() + " must be >= 0");
  }
  void flag(const std::string& key, bool& x) {
    used_.insert(key);
    if (const Node n = node_[key]; n.defined()) x = n.flag();
  }
  void text(const std::string& key, std::string& x) {
    used_.insert(key);
    const Node n = node_[key];
    if (!n.defined()) return;
    if (!n.isScalar()) n.fail("not a word");
    x = n.text();
  }
  Node child(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }
  void rejectUnknown() const {
    for (const std::string& k : node_.keys())
      if (!used_.count(k)) fail(k, "unknown key");
  }

 private:
  Node node_;
  std::set<std::string> used_;
};

WalkSettings readWalkSettings(const Node& node) {
  WalkSettings w;
  if (!node.isMap()) node.fail("missing or not a map");
  WalkNode n(node);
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
  if (const Node z = n.child("zmp_offset"); z.defined()) {
    if (!z.isList() || z.size() != 2) n.fail("zmp_offset", "needs [x, y] in the sole frame");
    for (int i = 0; i < 2; ++i) w.zmp_offset[i] = z[static_cast<std::size_t>(i)].number();
  }
  if (const Node p = n.child("preview"); p.defined()) {
    WalkNode pn(p);
    pn.number("dt", w.preview.dt);
    pn.number("horizon", w.preview.horizon);
    pn.number("q_zmp", w.preview.q_zmp);
    pn.number("r_jerk", w.preview.r_jerk);
    pn.rejectUnknown();
  }
  if (const Node c = n.child("contacts"); c.defined()) {
    WalkNode cn(c);
    cn.text("left", w.left_contact);
    cn.text("right", w.right_contact);
    cn.rejectUnknown();
  }
  if (const Node c = n.child("foot_tasks"); c.defined()) {
    WalkNode cn(c);
    cn.text("left", w.left_task);
    cn.text("right", w.right_task);
    cn.rejectUnknown();
  }
  n.text("com_task", w.com_task);
  w.posture_follows_plan = n.child("posture").choice({"plan", "initial"}, 0) == 0;
  if (const Node t = n.child("tank_design"); t.defined()) {
    WalkNode tn(t);
    tn.flag("enabled", w.tank_design.enabled);
    tn.number("energy_margin", w.tank_design.energy_margin);
    tn.number("power_margin", w.tank_design.power_margin);
    if (const Node f = tn.child("joint_friction"); f.defined()) {
      WalkNode fn(f);
      fn.number("coulomb", w.tank_design.joint_coulomb, false);
      fn.number("viscous", w.tank_design.joint_viscous, false);
      fn.rejectUnknown();
    }
    tn.rejectUnknown();
  }
  if (const Node l = n.child("limits"); l.defined()) {
    WalkNode ln(l);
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

/// Axis index and sign of the body axis closest to world +z.
std::pair<int, double> topAxis(const Eigen::Matrix3d& R) {
  int best = 0;
  double best_z = -2.0, sign = 1.0;
  for (int a = 0; a < 3; ++a)
    for (double sg : {1.0, -1.0})
      if (sg * R(2, a) > best_z) {
        best_z = sg * R(2, a);
        best = a;
        sign = sg;
      }
  return {best, sign};
}

}  // namespace

Eigen::Vector3d ScenarioBody::topCentre() const {
  const Eigen::Matrix3d R = orientation.toRotationMatrix();
  const auto [axis, sign] = topAxis(R);
  return position + sign * 0.5 * size[axis] * R.col(axis);
}

Eigen::Vector3d ScenarioBody::topNormal() const {
  const Eigen::Matrix3d R = orientation.toRotationMatrix();
  const auto [axis, sign] = topAxis(R);
  return sign * R.col(axis);
}

const ScenarioBody& Scenario::body(const std::string& body_name) const {
  std::string known;
  for (const auto& b : bodies) {
    if (b.name == body_name) return b;
    known += (known.empty() ? "" : ", ") + b.name;
  }
  throw ScenarioError(file + ": no body named '" + body_name + "' in sim.bodies (known: " + known +
                      ")");
}

namespace {
/// The keys of the controller and sim sections that are the scenario's own: never merged into
/// the controller file, never passed on to the referenced files by an override.
const std::set<std::string> kScenarioControllerKeys = {"config", "contact_loss", "response",
                                                       "force_sensor", "pacing"};
const std::set<std::string> kScenarioSimKeys = {"config", "bodies"};
}  // namespace

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  Scenario s;
  if (!fs::exists(path)) throw ScenarioError(path + ": no such scenario file");
  s.file = fs::weakly_canonical(path).string();
  s.dir = fs::path(s.file).parent_path().string();
  Node root = Node::loadFile(s.file);
  if (!root.isMap()) throw ScenarioError(s.file + ": the scenario is not a map");
  // An override of `controller.` or `sim.` that the scenario's own section cannot take (a key
  // or a list entry it does not have) reaches the file the section references: the controller
  // file (applied after the merge below) or the plant file (sim_bridge applies it on loading).
  // The keys only a scenario has (controller.config, .contact_loss, .response, .force_sensor,
  // .pacing; sim.config, sim.bodies) stay the scenario's.
  std::vector<std::string> controller_sets;
  for (const std::string& o : overrides) {
    const bool ctl = o.rfind("controller.", 0) == 0, sim = o.rfind("sim.", 0) == 0;
    const std::string rest = o.substr(ctl ? 11 : sim ? 4 : 0);
    const std::string first = rest.substr(0, std::min(rest.find('.'), rest.find('=')));
    if ((!ctl && !sim) || (ctl ? kScenarioControllerKeys : kScenarioSimKeys).count(first)) {
      config::applySets(root, {o});
      continue;
    }
    try {
      config::applySets(root, {o});
    } catch (const config::ConfigError&) {
      (ctl ? controller_sets : s.sim_overrides).push_back(rest);
    }
  }
  s.root = root;
  root.onlyKeys({"name", "duration", "robot", "sim", "controller", "planner", "monitor"});

  s.name = need(root, "name").text();
  const Node duration = need(root, "duration");
  s.duration = duration.number();
  if (!(s.duration > 0.0)) duration.fail("value " + std::to_string(s.duration) + " must be > 0");
  s.robot_yaml = existingPath(need(root, "robot"), s.dir);

  const Node sim = need(root, "sim");
  sim.onlyKeys({"config", "bodies"});  // the plant's own keys belong in its file (sim.config)
  s.sim_config = existingPath(need(sim, "config"), s.dir);
  s.sim_bodies = need(sim, "bodies");
  if (!s.sim_bodies.isList()) s.sim_bodies.fail("is not a list");
  for (const Node& b : s.sim_bodies.items()) {
    ScenarioBody body;
    body.name = need(b, "name").text();
    body.size = vec3(b["size"]);
    body.position = vec3(b["position"]);
    if (const Node qn = b["quaternion_xyzw"]; qn.defined()) {
      const std::vector<double> q = qn.numbers(4);
      body.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
    }
    if (const Node r = b["remove_at"]; r.defined()) body.remove_at = r.number();
    s.bodies.push_back(body);
  }

  const Node ctl = need(root, "controller");
  s.controller_source = existingPath(need(ctl, "config"), s.dir);
  const Node base = Node::loadFile(s.controller_source);
  Node over = Node::emptyMap(s.file);
  for (const std::string& k : ctl.keys())
    if (!kScenarioControllerKeys.count(k)) over.set(k, ctl[k]);
  s.controller = Node::merged(base, over);
  for (const std::string& o : controller_sets) {
    try {
      config::applySets(s.controller, {o}, config::SetRules{"", false, "controller."});
    } catch (const config::ConfigError& e) {
      throw ScenarioError(
          s.file + ": override 'controller." + o +
          "': not in the scenario's controller section, nor in its file: " + e.what());
    }
  }
  s.mode = s.controller["mode"].text("passive");
  if (s.mode != "passive" && s.mode != "classic")
    ctl["mode"].fail("'" + s.mode + "' is not passive or classic");

  // A walk has no force contact: the three sections are optional there (defaults).
  const bool walk = root["planner"]["walk"].defined();
  if (!walk || ctl.has("contact_loss") || ctl.has("response") || ctl.has("force_sensor")) {
    const Node cl = need(ctl, "contact_loss");
    cl.onlyKeys(
        {"min_desired_force", "force_fraction", "force_floor", "debounce", "max_normal_travel"});
    s.contact_loss.min_desired_force = need(cl, "min_desired_force").number();
    s.contact_loss.force_fraction = need(cl, "force_fraction").number();
    s.contact_loss.force_floor = need(cl, "force_floor").number();
    s.contact_loss.debounce = need(cl, "debounce").number();
    s.contact_loss.max_normal_travel = need(cl, "max_normal_travel").number();
    s.contact_loss.stream_gap = cl["stream_gap"].number(s.contact_loss.stream_gap);
    s.contact_loss.gap_settle = cl["gap_settle"].number(s.contact_loss.gap_settle);
    if (const std::string why = s.contact_loss.validate(); !why.empty())
      cl.fail(why.substr(0, why.find(':')), why.substr(why.find(':') + 2));
    const Node resp = need(ctl, "response");
    resp.onlyKeys({"release_duration", "hold_hand"});
    const Node release = need(resp, "release_duration");
    s.response.release_duration = release.number();
    if (!(s.response.release_duration >= 0.0)) release.fail("must be >= 0");
    s.response.hold_hand = need(resp, "hold_hand").flag();
    const Node sensor = need(ctl, "force_sensor");
    sensor.onlyKeys({"filter_time_constant"});
    const Node ftc = need(sensor, "filter_time_constant");
    s.force_sensor.filter_time_constant = ftc.number();
    if (s.force_sensor.filter_time_constant < 0.0) ftc.fail("must be >= 0");
  }

  if (const Node pace = ctl["pacing"]; pace.defined()) {
    pace.onlyKeys({"enabled", "time_constant"});
    s.pacing.enabled = pace["enabled"].flag(s.pacing.enabled);
    s.pacing.time_constant = pace["time_constant"].inRange(1e-3, 10.0, s.pacing.time_constant);
  }

  s.planner = need(root, "planner");
  if (walk)
    s.planner.onlyKeys({"walk", "terrain", "posture_task"});
  else
    s.planner.onlyKeys({"tool_frame", "hand_task", "contact", "force_task", "target_body",
                        "posture_task", "ik_joints", "timeline"});
  if (s.planner.has("posture_task")) s.script.posture_task = s.planner["posture_task"].text();
  if (walk) {
    s.walk = readWalkSettings(s.planner["walk"]);
  } else {
    ScriptNames& n = s.script;
    n.tool_frame = need(s.planner, "tool_frame").text();
    n.hand_task = need(s.planner, "hand_task").text();
    n.contact = need(s.planner, "contact").text();
    n.force_task = need(s.planner, "force_task").text();
    n.target_body = need(s.planner, "target_body").text();
    n.posture_task = need(s.planner, "posture_task").text();
  }
  need(root, "monitor");
  s.monitor = config::readMonitorSection(root);
  return s;
}

}  // namespace passid::scenario
