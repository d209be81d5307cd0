// The plant file -> PlantConfig with messages that name the file, the field and the offending
// value.
#include "passid/sim_bridge/plant_config.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace passid::sim_bridge {

namespace fs = std::filesystem;

namespace {

using config::Node;

/// A section that must be a map of these keys (absent or null: nothing to read).
void section(const Node& node, const std::vector<std::string>& keys) {
  if (node.isNull()) return;
  if (!node.isMap()) node.fail("expected a map, got " + node.dump());
  node.onlyKeys(keys);
}

template <int N>
Eigen::Matrix<double, N, 1> vector(const Node& node, const Eigen::Matrix<double, N, 1>& fallback) {
  if (node.isNull()) return fallback;
  if (!node.isList() || node.size() != N)
    node.fail("value " + node.dump() + " must be a list of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> x;
  for (int i = 0; i < N; ++i) x[i] = node[static_cast<std::size_t>(i)].number();
  return x;
}

NoiseSpec noise(const Node& node) {
  section(node, {"stddev", "bias"});
  NoiseSpec n;
  if (node.isNull()) return n;
  n.stddev = node["stddev"].nonNegative(0.0);
  n.bias = node["bias"].number(0.0);
  return n;
}

void readRobotYaml(PlantConfig& c) {
  const Node robot = Node::loadFile(c.robot_yaml);
  const fs::path dir = fs::path(c.robot_yaml).parent_path();
  c.urdf = fs::weakly_canonical(dir / robot["urdf"].text()).string();
  if (!fs::is_regular_file(c.urdf)) robot["urdf"].fail("file '" + c.urdf + "' does not exist");
  const Node hs = robot["half_sitting"];
  if (!hs.isMap()) hs.fail("is missing");
  c.half_sitting_base_position = vector<3>(hs["base_position"], Eigen::Vector3d::Zero());
  c.half_sitting_base_quaternion_xyzw =
      vector<4>(hs["base_quaternion_xyzw"], Eigen::Vector4d(0, 0, 0, 1));
  const Node joints = hs["joints"];
  if (!joints.isMap()) joints.fail("is missing");
  for (const std::string& name : joints.keys())
    c.half_sitting_joints[name] = joints[name].number(0.0);
  const Node feet = robot["contacts"]["feet"]["frames"];
  if (!feet.isList() || feet.size() == 0) feet.fail("is missing");
  for (const Node& f : feet.items()) c.sole_frames.push_back(f.text());
}

}  // namespace

BoxConfig readBox(const Node& node) {
  section(node, {"name", "type", "size", "position", "quaternion_xyzw", "mass", "friction",
                 "restitution", "add_at", "remove_at"});
  if (!node.isMap()) node.fail("expected a map with name, size, position, ...");
  BoxConfig b;
  b.name = node["name"].text();
  if (node["type"].defined() && node["type"].text() != "box")
    node["type"].fail("value " + node["type"].dump() + " is not a known body type (only 'box')");
  b.size = vector<3>(node["size"], b.size);
  if (!(b.size.minCoeff() > 0.0))
    node["size"].fail("value " + node["size"].dump() + " must be > 0");
  b.position = vector<3>(node["position"], b.position);
  b.quaternion_xyzw = vector<4>(node["quaternion_xyzw"], b.quaternion_xyzw);
  if (!(b.quaternion_xyzw.norm() > 1e-9))
    node["quaternion_xyzw"].fail("value must be a non-zero quaternion");
  b.quaternion_xyzw.normalize();
  b.mass = node["mass"].nonNegative(b.mass);
  b.friction = node["friction"].nonNegative(b.friction);
  b.restitution = node["restitution"].nonNegative(b.restitution);
  b.add_at = node["add_at"].nonNegative(b.add_at);
  if (node["remove_at"].defined()) b.remove_at = node["remove_at"].nonNegative(b.remove_at);
  if (!(b.remove_at > b.add_at))
    node["remove_at"].fail("value " + node["remove_at"].dump() + " must be later than add_at");
  return b;
}

PlantConfig loadPlantConfig(const std::string& path, const std::vector<std::string>& overrides) {
  if (!fs::is_regular_file(path))
    throw ConfigError("plant configuration file '" + path + "' does not exist");
  Node root = Node::loadFile(path);
  config::applySets(root, overrides, config::SetRules{"", false, "sim."});
  PlantConfig c;
  c.source = path;
  section(root, {"robot", "simulation", "solver", "contact", "joints", "actuators", "encoders",
                 "world", "sensors", "fall_detection"});

  const Node robot = root["robot"];
  section(robot, {"model"});
  const std::string model = robot["model"].text();
  c.robot_yaml = fs::weakly_canonical(fs::path(path).parent_path() / model).string();
  if (!fs::is_regular_file(c.robot_yaml))
    robot["model"].fail("file '" + c.robot_yaml + "' does not exist");

  const Node sim = root["simulation"];
  section(sim, {"time_step", "gravity"});
  c.time_step = sim["time_step"].positive(c.time_step);
  c.gravity = vector<3>(sim["gravity"], c.gravity);

  const Node solver = root["solver"];
  section(solver, {"iterations", "erp2", "split_impulse", "friction_directions",
                   "warm_starting_factor", "residual_threshold"});
  c.solver.residual_threshold =
      solver["residual_threshold"].nonNegative(c.solver.residual_threshold);
  c.solver.iterations = solver["iterations"].integer(c.solver.iterations);
  c.solver.erp2 = solver["erp2"].number(c.solver.erp2);
  c.solver.split_impulse = solver["split_impulse"].flag(c.solver.split_impulse);
  c.solver.friction_directions =
      solver["friction_directions"].integer(c.solver.friction_directions);
  c.solver.warm_starting_factor =
      solver["warm_starting_factor"].number(c.solver.warm_starting_factor);

  const Node contact = root["contact"];
  section(contact, {"collision_margin", "robot_friction", "restitution"});
  c.contact.collision_margin = contact["collision_margin"].positive(c.contact.collision_margin);
  c.contact.robot_friction = contact["robot_friction"].nonNegative(c.contact.robot_friction);
  c.contact.restitution = contact["restitution"].nonNegative(c.contact.restitution);

  const Node joints = root["joints"];
  section(joints, {"default", "overrides", "position_limits"});
  c.joint_position_limits = joints["position_limits"].flag(c.joint_position_limits);
  const auto readFriction = [](const Node& n, JointFriction f) {
    section(n, {"damping", "friction"});
    if (n.isNull()) return f;
    f.damping = n["damping"].nonNegative(f.damping);
    f.friction = n["friction"].nonNegative(f.friction);
    return f;
  };
  c.joint_default = readFriction(joints["default"], c.joint_default);
  if (const Node o = joints["overrides"]; !o.isNull()) {
    if (!o.isMap()) o.fail("expected a map joint -> {...}");
    for (const std::string& name : o.keys())
      c.joint_overrides[name] = readFriction(o[name], c.joint_default);
  }

  const Node world = root["world"];
  section(world, {"ground", "bodies"});
  const Node ground = world["ground"];
  section(ground, {"enabled", "height", "friction", "restitution"});
  c.ground.enabled = ground["enabled"].flag(c.ground.enabled);
  c.ground.height = ground["height"].number(c.ground.height);
  c.ground.friction = ground["friction"].nonNegative(c.ground.friction);
  c.ground.restitution = ground["restitution"].nonNegative(c.ground.restitution);
  if (const Node bodies = world["bodies"]; !bodies.isNull()) {
    if (!bodies.isList()) bodies.fail("expected a list of bodies");
    for (const Node& b : bodies.items()) c.boxes.push_back(readBox(b));
  }

  const Node act = root["actuators"];
  section(act, {"delay_steps", "time_constant"});
  c.actuators.delay_steps = act["delay_steps"].integer(c.actuators.delay_steps);
  c.actuators.time_constant = act["time_constant"].nonNegative(c.actuators.time_constant);
  const Node enc = root["encoders"];
  section(enc, {"counts_per_revolution", "velocity", "velocity_cutoff"});
  c.encoders.counts_per_revolution =
      enc["counts_per_revolution"].nonNegative(c.encoders.counts_per_revolution);
  c.encoders.differentiated_velocity = enc["velocity"].choice({"exact", "differentiated"}, 0) == 1;
  c.encoders.velocity_cutoff = enc["velocity_cutoff"].nonNegative(c.encoders.velocity_cutoff);

  const Node sensors = root["sensors"];
  section(sensors, {"imu_frame", "force_torque", "noise"});
  if (sensors["imu_frame"].defined()) c.imu_frame = sensors["imu_frame"].text();
  if (const Node ft = sensors["force_torque"]; !ft.isNull()) {
    if (!ft.isList()) ft.fail("expected a list of sensors");
    for (const Node& s : ft.items()) {
      section(s, {"name", "frame", "measured_subtree"});
      c.force_torque.push_back({s["name"].text(), s["frame"].text(), s["measured_subtree"].text()});
    }
  }
  const Node n = sensors["noise"];
  section(n, {"seed", "joint_position", "joint_velocity", "joint_torque", "imu_orientation",
              "imu_angular_velocity", "imu_linear_acceleration", "ft_force", "ft_torque"});
  if (!n.isNull()) {
    c.noise.seed = static_cast<unsigned>(n["seed"].integer(1));
    c.noise.joint_position = noise(n["joint_position"]);
    c.noise.joint_velocity = noise(n["joint_velocity"]);
    c.noise.joint_torque = noise(n["joint_torque"]);
    c.noise.imu_orientation = noise(n["imu_orientation"]);
    c.noise.imu_angular_velocity = noise(n["imu_angular_velocity"]);
    c.noise.imu_linear_acceleration = noise(n["imu_linear_acceleration"]);
    c.noise.ft_force = noise(n["ft_force"]);
    c.noise.ft_torque = noise(n["ft_torque"]);
  }

  const Node fall = root["fall_detection"];
  section(fall, {"base_height_min", "allowed_ground_links"});
  c.fall.base_height_min = fall["base_height_min"].number(c.fall.base_height_min);
  if (const Node allowed = fall["allowed_ground_links"]; !allowed.isNull()) {
    if (!allowed.isList()) allowed.fail("expected a list");
    for (const Node& l : allowed.items()) c.fall.allowed_ground_links.push_back(l.text());
  }

  readRobotYaml(c);
  validate(c);
  return c;
}

void validate(const PlantConfig& c) {
  const auto fail = [&c](const std::string& field, const std::string& what) {
    throw ConfigError(c.source + ": " + field + ": " + what);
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
  if (c.actuators.delay_steps < 0 || c.actuators.delay_steps > 100)
    fail("actuators.delay_steps",
         "value " + std::to_string(c.actuators.delay_steps) + " must be in [0, 100] steps");
  if (!(c.actuators.time_constant >= 0.0 && c.actuators.time_constant <= 1.0))
    fail("actuators.time_constant",
         "value " + num(c.actuators.time_constant) + " must be in [0, 1] s");
  if (!std::isfinite(c.encoders.counts_per_revolution) || c.encoders.counts_per_revolution < 0.0)
    fail("encoders.counts_per_revolution",
         "value " + num(c.encoders.counts_per_revolution) + " must be >= 0 (0: exact)");
  if (!(c.encoders.velocity_cutoff >= 0.0 && c.encoders.velocity_cutoff < 0.5 / c.time_step))
    fail("encoders.velocity_cutoff", "value " + num(c.encoders.velocity_cutoff) +
                                         " must be in [0, " + num(0.5 / c.time_step) +
                                         ") Hz (below the plant's Nyquist rate)");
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
