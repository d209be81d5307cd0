// YAML -> PlantConfig with messages that name the file, the field and the offending value.
#include "passid/sim_bridge/plant_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace passid::sim_bridge {

namespace fs = std::filesystem;

namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw ConfigError(source_ + ": field '" + field + "': " + what);
  }

  static std::string show(const YAML::Node& node) {
    if (!node.IsDefined()) return "<missing>";
    YAML::Emitter e;
    e << YAML::Flow << node;
    return e.c_str();
  }

  void onlyKeys(const YAML::Node& node, const std::string& field,
                const std::set<std::string>& keys) const {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) fail(field, "expected a map, got " + show(node));
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!keys.count(key)) {
        std::string known;
        for (const auto& k : keys) known += (known.empty() ? "" : ", ") + k;
        fail(join(field, key), "unknown key (expected one of: " + known + ")");
      }
    }
  }

  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

  double number(const YAML::Node& node, const std::string& field, double fallback) const {
    if (!node.IsDefined() || node.IsNull()) return fallback;
    try {
      const double x = node.as<double>();
      if (std::isnan(x)) fail(field, "value " + show(node) + " is not a number");
      return x;
    } catch (const YAML::Exception&) {
      fail(field, "value " + show(node) + " is not a number");
    }
  }
  double nonNegative(const YAML::Node& node, const std::string& field, double fallback) const {
    const double x = number(node, field, fallback);
    if (!(x >= 0.0)) fail(field, "value " + show(node) + " must be >= 0");
    return x;
  }
  double positive(const YAML::Node& node, const std::string& field, double fallback) const {
    const double x = number(node, field, fallback);
    if (!(x > 0.0) || !std::isfinite(x)) fail(field, "value " + show(node) + " must be > 0");
    return x;
  }
  int integer(const YAML::Node& node, const std::string& field, int fallback) const {
    if (!node.IsDefined() || node.IsNull()) return fallback;
    try {
      return node.as<int>();
    } catch (const YAML::Exception&) {
      fail(field, "value " + show(node) + " is not an integer");
    }
  }
  bool boolean(const YAML::Node& node, const std::string& field, bool fallback) const {
    if (!node.IsDefined() || node.IsNull()) return fallback;
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field, "value " + show(node) + " is not true/false");
    }
  }
  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsDefined() || node.IsNull()) fail(field, "is missing");
    if (!node.IsScalar()) fail(field, "value " + show(node) + " is not a string");
    return node.as<std::string>();
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const YAML::Node& node, const std::string& field,
                                     const Eigen::Matrix<double, N, 1>& fallback) const {
    if (!node.IsDefined() || node.IsNull()) return fallback;
    if (!node.IsSequence() || node.size() != N)
      fail(field, "value " + show(node) + " must be a list of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> x;
    for (int i = 0; i < N; ++i) x[i] = number(node[i], field + "[" + std::to_string(i) + "]", 0.0);
    return x;
  }
  NoiseSpec noise(const YAML::Node& node, const std::string& field) const {
    onlyKeys(node, field, {"stddev", "bias"});
    NoiseSpec n;
    if (!node.IsDefined() || node.IsNull()) return n;
    n.stddev = nonNegative(node["stddev"], join(field, "stddev"), 0.0);
    n.bias = number(node["bias"], join(field, "bias"), 0.0);
    return n;
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

YAML::Node loadFile(const std::string& path, const std::string& what) {
  if (!fs::is_regular_file(path)) throw ConfigError(what + " file '" + path + "' does not exist");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
}

BoxConfig readBox(const Reader& r, const YAML::Node& node, const std::string& field) {
  r.onlyKeys(node, field,
             {"name", "type", "size", "position", "quaternion_xyzw", "mass", "friction",
              "restitution", "add_at", "remove_at"});
  if (!node.IsMap()) r.fail(field, "expected a map with name, size, position, ...");
  BoxConfig b;
  b.name = r.text(node["name"], Reader::join(field, "name"));
  if (node["type"].IsDefined() && r.text(node["type"], Reader::join(field, "type")) != "box")
    r.fail(Reader::join(field, "type"),
           "value " + Reader::show(node["type"]) + " is not a known body type (only 'box')");
  b.size = r.vector<3>(node["size"], Reader::join(field, "size"), b.size);
  if (!(b.size.minCoeff() > 0.0))
    r.fail(Reader::join(field, "size"), "value " + Reader::show(node["size"]) + " must be > 0");
  b.position = r.vector<3>(node["position"], Reader::join(field, "position"), b.position);
  b.quaternion_xyzw = r.vector<4>(node["quaternion_xyzw"], Reader::join(field, "quaternion_xyzw"),
                                  b.quaternion_xyzw);
  if (!(b.quaternion_xyzw.norm() > 1e-9))
    r.fail(Reader::join(field, "quaternion_xyzw"), "value must be a non-zero quaternion");
  b.quaternion_xyzw.normalize();
  b.mass = r.nonNegative(node["mass"], Reader::join(field, "mass"), b.mass);
  b.friction = r.nonNegative(node["friction"], Reader::join(field, "friction"), b.friction);
  b.restitution =
      r.nonNegative(node["restitution"], Reader::join(field, "restitution"), b.restitution);
  b.add_at = r.nonNegative(node["add_at"], Reader::join(field, "add_at"), b.add_at);
  b.remove_at = r.nonNegative(node["remove_at"], Reader::join(field, "remove_at"), b.remove_at);
  if (!(b.remove_at > b.add_at))
    r.fail(Reader::join(field, "remove_at"),
           "value " + Reader::show(node["remove_at"]) + " must be later than add_at");
  return b;
}

void readRobotYaml(PlantConfig& c) {
  const YAML::Node robot = loadFile(c.robot_yaml, c.source + ": field 'robot.model':");
  const Reader r(c.robot_yaml);
  const fs::path dir = fs::path(c.robot_yaml).parent_path();
  c.urdf = fs::weakly_canonical(dir / r.text(robot["urdf"], "urdf")).string();
  if (!fs::is_regular_file(c.urdf)) r.fail("urdf", "file '" + c.urdf + "' does not exist");
  const YAML::Node hs = robot["half_sitting"];
  if (!hs.IsMap()) r.fail("half_sitting", "is missing");
  c.half_sitting_base_position =
      r.vector<3>(hs["base_position"], "half_sitting.base_position", Eigen::Vector3d::Zero());
  c.half_sitting_base_quaternion_xyzw = r.vector<4>(
      hs["base_quaternion_xyzw"], "half_sitting.base_quaternion_xyzw", Eigen::Vector4d(0, 0, 0, 1));
  if (!hs["joints"].IsMap()) r.fail("half_sitting.joints", "is missing");
  for (const auto& kv : hs["joints"]) {
    const std::string name = kv.first.as<std::string>();
    c.half_sitting_joints[name] = r.number(kv.second, "half_sitting.joints." + name, 0.0);
  }
  const YAML::Node feet = robot["contacts"]["feet"]["frames"];
  if (!feet.IsSequence() || feet.size() == 0) r.fail("contacts.feet.frames", "is missing");
  for (std::size_t i = 0; i < feet.size(); ++i)
    c.sole_frames.push_back(r.text(feet[i], "contacts.feet.frames[" + std::to_string(i) + "]"));
}

}  // namespace

BoxConfig parseBox(const std::string& yaml_text, const std::string& source) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML: " + e.what());
  }
  return readBox(Reader(source), node, "");
}

PlantConfig loadPlantConfig(const std::string& path) {
  const YAML::Node root = loadFile(path, "plant configuration");
  const Reader r(path);
  PlantConfig c;
  c.source = path;
  r.onlyKeys(
      root, "",
      {"robot", "simulation", "solver", "contact", "joints", "world", "sensors", "fall_detection"});

  const YAML::Node robot = root["robot"];
  r.onlyKeys(robot, "robot", {"model"});
  const std::string model = r.text(robot["model"], "robot.model");
  c.robot_yaml = fs::weakly_canonical(fs::path(path).parent_path() / model).string();
  if (!fs::is_regular_file(c.robot_yaml))
    r.fail("robot.model", "file '" + c.robot_yaml + "' does not exist");

  const YAML::Node sim = root["simulation"];
  r.onlyKeys(sim, "simulation", {"time_step", "gravity"});
  c.time_step = r.positive(sim["time_step"], "simulation.time_step", c.time_step);
  c.gravity = r.vector<3>(sim["gravity"], "simulation.gravity", c.gravity);

  const YAML::Node solver = root["solver"];
  r.onlyKeys(solver, "solver",
             {"iterations", "erp2", "split_impulse", "friction_directions", "warm_starting_factor",
              "residual_threshold"});
  c.solver.residual_threshold = r.nonNegative(
      solver["residual_threshold"], "solver.residual_threshold", c.solver.residual_threshold);
  c.solver.iterations = r.integer(solver["iterations"], "solver.iterations", c.solver.iterations);
  c.solver.erp2 = r.number(solver["erp2"], "solver.erp2", c.solver.erp2);
  c.solver.split_impulse =
      r.boolean(solver["split_impulse"], "solver.split_impulse", c.solver.split_impulse);
  c.solver.friction_directions = r.integer(
      solver["friction_directions"], "solver.friction_directions", c.solver.friction_directions);
  c.solver.warm_starting_factor = r.number(
      solver["warm_starting_factor"], "solver.warm_starting_factor", c.solver.warm_starting_factor);

  const YAML::Node contact = root["contact"];
  r.onlyKeys(contact, "contact", {"collision_margin", "robot_friction", "restitution"});
  c.contact.collision_margin = r.positive(contact["collision_margin"], "contact.collision_margin",
                                          c.contact.collision_margin);
  c.contact.robot_friction =
      r.nonNegative(contact["robot_friction"], "contact.robot_friction", c.contact.robot_friction);
  c.contact.restitution =
      r.nonNegative(contact["restitution"], "contact.restitution", c.contact.restitution);

  const YAML::Node joints = root["joints"];
  r.onlyKeys(joints, "joints", {"default", "overrides", "position_limits"});
  c.joint_position_limits =
      r.boolean(joints["position_limits"], "joints.position_limits", c.joint_position_limits);
  const auto readFriction = [&r](const YAML::Node& n, const std::string& field, JointFriction f) {
    r.onlyKeys(n, field, {"damping", "friction"});
    if (!n.IsDefined() || n.IsNull()) return f;
    f.damping = r.nonNegative(n["damping"], Reader::join(field, "damping"), f.damping);
    f.friction = r.nonNegative(n["friction"], Reader::join(field, "friction"), f.friction);
    return f;
  };
  c.joint_default = readFriction(joints["default"], "joints.default", c.joint_default);
  if (joints["overrides"].IsDefined() && !joints["overrides"].IsNull()) {
    if (!joints["overrides"].IsMap()) r.fail("joints.overrides", "expected a map joint -> {...}");
    for (const auto& kv : joints["overrides"]) {
      const std::string name = kv.first.as<std::string>();
      c.joint_overrides[name] =
          readFriction(kv.second, "joints.overrides." + name, c.joint_default);
    }
  }

  const YAML::Node world = root["world"];
  r.onlyKeys(world, "world", {"ground", "bodies"});
  const YAML::Node ground = world["ground"];
  r.onlyKeys(ground, "world.ground", {"enabled", "height", "friction", "restitution"});
  c.ground.enabled = r.boolean(ground["enabled"], "world.ground.enabled", c.ground.enabled);
  c.ground.height = r.number(ground["height"], "world.ground.height", c.ground.height);
  c.ground.friction = r.nonNegative(ground["friction"], "world.ground.friction", c.ground.friction);
  c.ground.restitution =
      r.nonNegative(ground["restitution"], "world.ground.restitution", c.ground.restitution);
  const YAML::Node bodies = world["bodies"];
  if (bodies.IsDefined() && !bodies.IsNull()) {
    if (!bodies.IsSequence()) r.fail("world.bodies", "expected a list of bodies");
    for (std::size_t i = 0; i < bodies.size(); ++i)
      c.boxes.push_back(readBox(r, bodies[i], "world.bodies[" + std::to_string(i) + "]"));
  }

  const YAML::Node sensors = root["sensors"];
  r.onlyKeys(sensors, "sensors", {"imu_frame", "force_torque", "noise"});
  if (sensors["imu_frame"].IsDefined())
    c.imu_frame = r.text(sensors["imu_frame"], "sensors.imu_frame");
  const YAML::Node ft = sensors["force_torque"];
  if (ft.IsDefined() && !ft.IsNull()) {
    if (!ft.IsSequence()) r.fail("sensors.force_torque", "expected a list of sensors");
    for (std::size_t i = 0; i < ft.size(); ++i) {
      const std::string f = "sensors.force_torque[" + std::to_string(i) + "]";
      r.onlyKeys(ft[i], f, {"name", "frame", "measured_subtree"});
      c.force_torque.push_back({r.text(ft[i]["name"], f + ".name"),
                                r.text(ft[i]["frame"], f + ".frame"),
                                r.text(ft[i]["measured_subtree"], f + ".measured_subtree")});
    }
  }
  const YAML::Node noise = sensors["noise"];
  r.onlyKeys(noise, "sensors.noise",
             {"seed", "joint_position", "joint_velocity", "joint_torque", "imu_orientation",
              "imu_angular_velocity", "imu_linear_acceleration", "ft_force", "ft_torque"});
  if (noise.IsDefined() && !noise.IsNull()) {
    c.noise.seed = static_cast<unsigned>(r.integer(noise["seed"], "sensors.noise.seed", 1));
    c.noise.joint_position = r.noise(noise["joint_position"], "sensors.noise.joint_position");
    c.noise.joint_velocity = r.noise(noise["joint_velocity"], "sensors.noise.joint_velocity");
    c.noise.joint_torque = r.noise(noise["joint_torque"], "sensors.noise.joint_torque");
    c.noise.imu_orientation = r.noise(noise["imu_orientation"], "sensors.noise.imu_orientation");
    c.noise.imu_angular_velocity =
        r.noise(noise["imu_angular_velocity"], "sensors.noise.imu_angular_velocity");
    c.noise.imu_linear_acceleration =
        r.noise(noise["imu_linear_acceleration"], "sensors.noise.imu_linear_acceleration");
    c.noise.ft_force = r.noise(noise["ft_force"], "sensors.noise.ft_force");
    c.noise.ft_torque = r.noise(noise["ft_torque"], "sensors.noise.ft_torque");
  }

  const YAML::Node fall = root["fall_detection"];
  r.onlyKeys(fall, "fall_detection", {"base_height_min", "allowed_ground_links"});
  c.fall.base_height_min =
      r.number(fall["base_height_min"], "fall_detection.base_height_min", c.fall.base_height_min);
  const YAML::Node allowed = fall["allowed_ground_links"];
  if (allowed.IsDefined() && !allowed.IsNull()) {
    if (!allowed.IsSequence()) r.fail("fall_detection.allowed_ground_links", "expected a list");
    for (std::size_t i = 0; i < allowed.size(); ++i)
      c.fall.allowed_ground_links.push_back(
          r.text(allowed[i], "fall_detection.allowed_ground_links[" + std::to_string(i) + "]"));
  }

  readRobotYaml(c);
  validate(c);
  return c;
}

void validate(const PlantConfig& c) {
  const auto fail = [&c](const std::string& field, const std::string& what) {
    throw ConfigError(c.source + ": field '" + field + "': " + what);
  };
  const auto num = [](double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  };
  if (!(c.time_step > 0.0) || c.time_step > 0.01)
    fail("simulation.time_step", "value " + num(c.time_step) + " must be in (0, 0.01] s");
  if (c.solver.iterations < 1 || c.solver.iterations > 1000)
    fail("solver.iterations",
         "value " + std::to_string(c.solver.iterations) + " must be in [1, 1000]");
  if (!(c.solver.erp2 >= 0.0 && c.solver.erp2 <= 1.0))
    fail("solver.erp2", "value " + num(c.solver.erp2) + " must be in [0, 1]");
  if (c.solver.friction_directions != 1 && c.solver.friction_directions != 2)
    fail("solver.friction_directions",
         "value " + std::to_string(c.solver.friction_directions) + " must be 1 or 2");
  if (!(c.solver.warm_starting_factor >= 0.0 && c.solver.warm_starting_factor <= 1.0))
    fail("solver.warm_starting_factor",
         "value " + num(c.solver.warm_starting_factor) + " must be in [0, 1]");
  std::set<std::string> names;
  for (std::size_t i = 0; i < c.boxes.size(); ++i) {
    const BoxConfig& b = c.boxes[i];
    const std::string f = "world.bodies[" + std::to_string(i) + "]";
    if (b.name.empty()) fail(f + ".name", "is empty");
    if (!names.insert(b.name).second) fail(f + ".name", "value '" + b.name + "' is used twice");
    if (!(b.mass >= 0.0) || !std::isfinite(b.mass))
      fail(f + ".mass", "value " + num(b.mass) + " must be >= 0 (0 = static)");
    if (!(b.size.minCoeff() > 0.0)) fail(f + ".size", "sizes must be > 0");
  }
  for (std::size_t i = 0; i < c.force_torque.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (c.force_torque[i].name == c.force_torque[j].name)
        fail("sensors.force_torque[" + std::to_string(i) + "].name",
             "value '" + c.force_torque[i].name + "' is used twice");
  if (c.force_torque.size() > 32) fail("sensors.force_torque", "at most 32 sensors");
}

}  // namespace passid::sim_bridge
