// Scenario file: overrides, relative paths, the controller merge and the typed sections.
#include "passid/planner_bridge/scenario.hpp"

#include <cmath>
#include <filesystem>

namespace passid::planner_bridge {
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
  const YAML::Node mon = r.require(root, "monitor", "scenario");
  s.monitor.tolerance = r.number(mon, "tolerance", "monitor");
  s.monitor.fall_height = r.number(mon, "fall_height", "monitor");
  s.monitor.force_settle = r.number(mon, "force_settle", "monitor");
  if (s.monitor.tolerance < 0.0) r.fail("monitor.tolerance", "must be >= 0");
  if (mon["independent_tolerance"]) {
    s.monitor.independent_tolerance = r.number(mon, "independent_tolerance", "monitor");
    if (!(s.monitor.independent_tolerance >= 0.0))
      r.fail("monitor.independent_tolerance", "must be >= 0");
  }
  return s;
}

}  // namespace passid::planner_bridge
