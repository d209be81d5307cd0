// Scenario file: overrides, relative paths, the controller merge and the typed sections.
#include "passid/scenario/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <set>

namespace passid::scenario {
namespace fs = std::filesystem;

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw ScenarioError(file_ + ": " + field + ": " + what);
  }
  YAML::Node require(const YAML::Node& node, const std::string& key,
                     const std::string& field) const {
    if (!node.IsMap()) fail(field, "is not a map");
    const YAML::Node n = node[key];
    if (!n) fail(field + "." + key, "missing");
    return n;
  }
  double number(const YAML::Node& node, const std::string& key, const std::string& field) const {
    double x = NAN;
    if (const std::string e = readFiniteNumber(require(node, key, field), &x); !e.empty())
      fail(field + "." + key, e);
    return x;
  }
  std::string text(const YAML::Node& node, const std::string& key, const std::string& field) const {
    const YAML::Node n = require(node, key, field);
    if (!n.IsScalar()) fail(field + "." + key, "'" + YAML::Dump(n) + "' is not a single word");
    return n.as<std::string>();
  }
  bool flag(const YAML::Node& node, const std::string& key, const std::string& field) const {
    const YAML::Node n = require(node, key, field);
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field + "." + key, "'" + YAML::Dump(n) + "' is not true/false");
    }
  }
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& key,
                       const std::string& field) const {
    const YAML::Node n = require(node, key, field);
    if (!n.IsSequence() || n.size() != 3) fail(field + "." + key, "needs a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      try {
        v[i] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(field + "." + key + "[" + std::to_string(i) + "]",
             "'" + YAML::Dump(n[i]) + "' is not a number");
      }
    }
    return v;
  }
  std::string path(const YAML::Node& node, const std::string& key, const std::string& field,
                   const std::string& dir) const {
    const fs::path p = fs::path(dir) / text(node, key, field);
    if (!fs::exists(p)) fail(field + "." + key, "no file '" + p.string() + "'");
    return fs::weakly_canonical(p).string();
  }

 private:
  std::string file_;
};

class WalkNode {
 public:
  WalkNode(const Scenario& s, YAML::Node node, std::string prefix = "planner.walk.")
      : file_(s.file), node_(std::move(node)), prefix_(std::move(prefix)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(file_ + ": " + prefix_ + key + ": " + what);
  }
  void number(const std::string& key, double& x, bool positive = true) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) return;
    if (const std::string e = readFiniteNumber(n, &x); !e.empty()) fail(key, e);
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

WalkSettings readWalkSettings(const Scenario& s) {
  WalkSettings w;
  const YAML::Node node = s.planner["walk"];
  if (!node || !node.IsMap()) throw ScenarioError(s.file + ": planner.walk: missing or not a map");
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
      if (const std::string e = readFiniteNumber(z[i], &w.zmp_offset[i]); !e.empty())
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

bool isIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

bool namedList(const YAML::Node& n) {
  if (!n.IsSequence()) return false;
  for (const auto& item : n)
    if (!item.IsMap() || !item["name"]) return false;
  return true;
}

}  // namespace

namespace {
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

void applyOverride(YAML::Node root, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError(source + ": override '" + assignment + "' is not key.path=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": override " + key + ": value '" + text + "' is not YAML (" +
                        e.what() + ")");
  }
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    const std::string here = walked.empty() ? p : walked + "." + p;
    if (p.empty()) throw ScenarioError(source + ": override '" + key + "': empty key");
    if (cur.IsSequence()) {
      if (!isIndex(p))
        throw ScenarioError(source + ": override " + key + ": " + walked + " is a list, '" + p +
                            "' is not an index");
      const std::size_t idx = std::stoul(p);
      if (idx >= cur.size())
        throw ScenarioError(source + ": override " + key + ": " + walked + " has " +
                            std::to_string(cur.size()) + " entries, no index " + p);
      if (last) {
        cur[idx] = value;
        return;
      }
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else if (cur.IsMap()) {
      const YAML::Node& ccur = cur;
      if (last) {
        cur[p] = value;
        return;
      }
      if (!ccur[p]) throw ScenarioError(source + ": override " + key + ": no key '" + here + "'");
      YAML::Node next = cur[p];
      cur.reset(next);
    } else {
      throw ScenarioError(source + ": override " + key + ": " + walked +
                          " is a value, not a map or a list");
    }
    walked = here;
  }
}

YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& over) {
  if (!base || base.IsNull()) return YAML::Clone(over);
  if (base.IsMap() && over.IsMap()) {
    YAML::Node out = YAML::Clone(base);
    for (const auto& kv : over) {
      const std::string k = kv.first.as<std::string>();
      const YAML::Node b = base[k];
      out[k] = b ? mergeYaml(b, kv.second) : YAML::Clone(kv.second);
    }
    return out;
  }
  if (namedList(base) && namedList(over)) {
    YAML::Node out = YAML::Clone(base);
    for (const auto& item : over) {
      const std::string n = item["name"].as<std::string>();
      bool found = false;
      for (std::size_t i = 0; i < out.size(); ++i)
        if (out[i]["name"].as<std::string>() == n) {
          out[i] = mergeYaml(base[i], item);
          found = true;
        }
      if (!found) out.push_back(YAML::Clone(item));
    }
    return out;
  }
  return YAML::Clone(over);
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  Scenario s;
  if (!fs::exists(path)) throw ScenarioError(path + ": no such scenario file");
  s.file = fs::weakly_canonical(path).string();
  s.dir = fs::path(s.file).parent_path().string();
  try {
    s.root = YAML::LoadFile(s.file);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(s.file + ": not valid YAML (" + e.what() + ")");
  }
  if (!s.root.IsMap()) throw ScenarioError(s.file + ": the scenario is not a map");
  for (const auto& o : overrides) applyOverride(s.root, o, s.file);
  const Reader r(s.file);
  const YAML::Node& root = s.root;

  s.name = r.text(root, "name", "scenario");
  s.duration = r.number(root, "duration", "scenario");
  if (!(s.duration > 0.0))
    r.fail("duration", "value " + std::to_string(s.duration) + " must be > 0");
  s.robot_yaml = r.path(root, "robot", "scenario", s.dir);

  const YAML::Node sim = r.require(root, "sim", "scenario");
  s.sim_config = r.path(sim, "config", "sim", s.dir);
  s.sim_bodies = r.require(sim, "bodies", "sim");
  if (!s.sim_bodies.IsSequence()) r.fail("sim.bodies", "is not a list");
  for (std::size_t i = 0; i < s.sim_bodies.size(); ++i) {
    const YAML::Node b = s.sim_bodies[i];
    const std::string f = "sim.bodies[" + std::to_string(i) + "]";
    ScenarioBody body;
    body.name = r.text(b, "name", f);
    body.size = r.vec3(b, "size", f);
    body.position = r.vec3(b, "position", f);
    if (b["quaternion_xyzw"]) {
      const YAML::Node qn = b["quaternion_xyzw"];
      if (!qn.IsSequence() || qn.size() != 4) r.fail(f + ".quaternion_xyzw", "needs 4 numbers");
      body.orientation = Eigen::Quaterniond(qn[3].as<double>(), qn[0].as<double>(),
                                            qn[1].as<double>(), qn[2].as<double>())
                             .normalized();
    }
    if (b["remove_at"]) body.remove_at = r.number(b, "remove_at", f);
    s.bodies.push_back(body);
  }

  const YAML::Node ctl = r.require(root, "controller", "scenario");
  s.controller_source = r.path(ctl, "config", "controller", s.dir);
  YAML::Node base;
  try {
    base = YAML::LoadFile(s.controller_source);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(s.controller_source + ": not valid YAML (" + e.what() + ")");
  }
  YAML::Node over(YAML::NodeType::Map);
  for (const auto& kv : ctl) {
    const std::string k = kv.first.as<std::string>();
    if (k != "config" && k != "contact_loss" && k != "response" && k != "force_sensor")
      over[k] = kv.second;
  }
  s.controller = mergeYaml(base, over);
  s.mode = s.controller["mode"] ? s.controller["mode"].as<std::string>() : "passive";
  if (s.mode != "passive" && s.mode != "classic")
    r.fail("controller.mode", "'" + s.mode + "' is not passive or classic");

  // A walk has no force contact: the three sections are optional there (defaults).
  const bool walk = root["planner"] && root["planner"]["walk"];
  if (!walk || ctl["contact_loss"] || ctl["response"] || ctl["force_sensor"]) {
    const YAML::Node cl = r.require(ctl, "contact_loss", "controller");
    const std::string f = "controller.contact_loss";
    s.contact_loss.min_desired_force = r.number(cl, "min_desired_force", f);
    s.contact_loss.force_fraction = r.number(cl, "force_fraction", f);
    s.contact_loss.force_floor = r.number(cl, "force_floor", f);
    s.contact_loss.debounce = r.number(cl, "debounce", f);
    s.contact_loss.max_normal_travel = r.number(cl, "max_normal_travel", f);
    if (const std::string why = s.contact_loss.validate(); !why.empty())
      r.fail(f + "." + why.substr(0, why.find(':')), why.substr(why.find(':') + 2));
    const YAML::Node resp = r.require(ctl, "response", "controller");
    s.response.release_duration = r.number(resp, "release_duration", "controller.response");
    if (!(s.response.release_duration >= 0.0))
      r.fail("controller.response.release_duration", "must be >= 0");
    s.response.hold_hand = r.flag(resp, "hold_hand", "controller.response");

    const YAML::Node fs_node = r.require(ctl, "force_sensor", "controller");
    s.force_sensor.filter_time_constant =
        r.number(fs_node, "filter_time_constant", "controller.force_sensor");
    if (s.force_sensor.filter_time_constant < 0.0)
      r.fail("controller.force_sensor.filter_time_constant", "must be >= 0");
  }

  s.planner = r.require(root, "planner", "scenario");
  if (s.planner["posture_task"])
    s.script.posture_task = r.text(s.planner, "posture_task", "planner");
  if (walk) {
    s.walk = readWalkSettings(s);
  } else {
    ScriptNames& n = s.script;
    n.tool_frame = r.text(s.planner, "tool_frame", "planner");
    n.hand_task = r.text(s.planner, "hand_task", "planner");
    n.contact = r.text(s.planner, "contact", "planner");
    n.force_task = r.text(s.planner, "force_task", "planner");
    n.target_body = r.text(s.planner, "target_body", "planner");
    n.posture_task = r.text(s.planner, "posture_task", "planner");
  }
  const YAML::Node mon = r.require(root, "monitor", "scenario");
  s.monitor.tolerance = r.number(mon, "tolerance", "monitor");
  s.monitor.fall_height = r.number(mon, "fall_height", "monitor");
  s.monitor.force_settle = r.number(mon, "force_settle", "monitor");
  if (s.monitor.tolerance < 0.0) r.fail("monitor.tolerance", "must be >= 0");
  return s;
}

}  // namespace passid::scenario
