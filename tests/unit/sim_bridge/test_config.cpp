// Bad plant configurations are refused with messages naming the file, the field and the value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "passid/scenario/scenario.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"
#include "plant_test_support.hpp"

namespace passid::sim_bridge {
namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The default config with `from` replaced by `to`, written to a temporary file (the robot
/// model path made absolute so that the copy still finds it).
std::string variant(const std::string& from, const std::string& to, const std::string& name) {
  std::string text = readText(test::defaultPlantConfig());
  const std::string model = "../robots/talos/talos.yaml";
  text.replace(text.find(model), model.size(), test::configPath("robots/talos/talos.yaml"));
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const fs::path dir = fs::temp_directory_path() / "passid_sim_config_test";
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

/// Runs f, expects a ConfigError whose message holds every one of `parts`.
template <class F>
void expectError(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const auto& p : parts)
      EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

TEST(SimPlantConfig, DefaultConfigLoadsAndBuilds) {
  const PlantConfig c = loadPlantConfig(test::defaultPlantConfig());
  EXPECT_DOUBLE_EQ(c.time_step, 0.001);
  EXPECT_EQ(c.solver.iterations, 30);
  EXPECT_EQ(c.force_torque.size(), 4u);
  EXPECT_EQ(c.half_sitting_joints.size(), 32u);
  Plant plant(c);
  EXPECT_FALSE(plant.fallen());
  EXPECT_NEAR(plant.q()[2], 1.01927, 1e-5);  // the soles on the ground, as talos.yaml says
}

TEST(SimPlantConfig, MissingFileIsNamed) {
  expectError([] { loadPlantConfig("/nonexistent/talos_plant.yaml"); },
              {"/nonexistent/talos_plant.yaml", "does not exist"});
  const std::string path = variant("model: " + test::configPath("robots/talos/talos.yaml"),
                                   "model: no_such_dir/robot.yaml", "bad_model");
  expectError([&] { loadPlantConfig(path); },
              {path, "robot.model", "no_such_dir/robot.yaml", "does not exist"});
}

TEST(SimPlantConfig, NegativeMassIsRefusedWithFileFieldAndValue) {
  const std::string path = variant(
      "  bodies: []",
      "  bodies:\n    - {name: block, size: [0.1, 0.1, 0.1], position: [0.5, 0, 0.05], mass: -2.5}",
      "negative_mass");
  expectError([&] { loadPlantConfig(path); }, {path, "world.bodies[0].mass", "-2.5", ">= 0"});
  Plant plant(loadPlantConfig(test::defaultPlantConfig()));
  BoxConfig box;
  box.name = "heavy";
  box.mass = -1.0;
  expectError([&] { plant.addBody(box); }, {"heavy", "mass", "-1"});
}

TEST(SimPlantConfig, UnknownBodiesAndFramesAreNamed) {
  Plant plant(loadPlantConfig(test::defaultPlantConfig()));
  expectError([&] { plant.removeBody("platform"); }, {"unknown body 'platform'"});
  expectError([&] { plant.applyBodyForce("platform", Eigen::Vector3d::UnitX()); },
              {"unknown body 'platform'"});
  const std::string frame =
      variant("frame: wrist_left_ft_link", "frame: wrist_left_sensor", "unknown_frame");
  expectError([&] { Plant p(loadPlantConfig(frame)); },
              {frame, "sensors.force_torque[0].frame", "wrist_left_sensor"});
  const std::string subtree = variant("measured_subtree: leg_left_6_link",
                                      "measured_subtree: left_foot", "unknown_subtree");
  expectError([&] { Plant p(loadPlantConfig(subtree)); },
              {subtree, "sensors.force_torque[2].measured_subtree", "left_foot"});
  const std::string joint =
      variant("  overrides: {}", "  overrides: {knee_joint: {damping: 0.1}}", "unknown_joint");
  expectError([&] { Plant p(loadPlantConfig(joint)); },
              {joint, "joints.overrides.knee_joint", "unknown joint"});
  const std::string link = variant("allowed_ground_links: [left_sole_link",
                                   "allowed_ground_links: [left_shoe", "unknown_link");
  expectError([&] { Plant p(loadPlantConfig(link)); },
              {link, "fall_detection.allowed_ground_links[0]", "left_shoe"});
}

TEST(SimPlantConfig, BadValuesAndKeysAreNamed) {
  const std::string key = variant("  erp2: 0.2", "  erp: 0.2", "unknown_key");
  expectError([&] { loadPlantConfig(key); }, {key, "solver.erp", "unknown key"});
  const std::string text = variant("time_step: 0.001", "time_step: fast", "not_a_number");
  expectError([&] { loadPlantConfig(text); },
              {text, "simulation.time_step", "fast", "not a number"});
  const std::string iterations = variant("iterations: 30", "iterations: 0", "iterations");
  expectError([&] { loadPlantConfig(iterations); }, {iterations, "solver.iterations", "0"});
  const std::string damping =
      variant("default: {damping: 0.05", "default: {damping: 50.0", "damping");
  expectError([&] { Plant p(loadPlantConfig(damping)); }, {damping, "joints.default", "too large"});
  const std::string twice = variant(
      "  bodies: []",
      "  bodies:\n    - {name: a, size: [1, 1, 1]}\n    - {name: a, size: [1, 1, 1]}", "twice");
  expectError([&] { loadPlantConfig(twice); }, {twice, "world.bodies[1].name", "used twice"});
  const std::string times =
      variant("  bodies: []",
              "  bodies:\n    - {name: a, size: [1, 1, 1], add_at: 2, remove_at: 1}", "times");
  expectError([&] { loadPlantConfig(times); },
              {times, "world.bodies[0].remove_at", "later than add_at"});
  const std::string size =
      variant("  bodies: []", "  bodies:\n    - {name: a, size: [1, 0, 1]}", "size");
  expectError([&] { loadPlantConfig(size); }, {size, "world.bodies[0].size"});
}

}  // namespace
}  // namespace passid::sim_bridge

namespace passid::sim_bridge {
namespace {

TEST(PlantConfig, ScenarioOverridesReachThePlantFile) {
  // sim.world and sim.solver are not keys of the scenario's sim section: they reach the plant
  // file it references (config/sim/talos_plant.yaml), with that file's errors.
  const std::string file = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  const scenario::Scenario s = scenario::loadScenario(
      file, {"sim.world.ground.friction=0.6", "sim.solver.iterations=20", "sim.bodies.0.mass=3"});
  const PlantConfig c = scenarioPlantConfig(s);
  EXPECT_DOUBLE_EQ(c.ground.friction, 0.6);
  EXPECT_EQ(c.solver.iterations, 20);
  ASSERT_FALSE(c.boxes.empty());
  EXPECT_DOUBLE_EQ(c.boxes[0].mass, 3.0);  // sim.bodies is the scenario's own
  EXPECT_DOUBLE_EQ(scenarioPlantConfig(scenario::loadScenario(file)).ground.friction, 0.8);
  Plant plant(c);  // a plant built from it steps
  plant.step(Eigen::VectorXd::Zero(plant.q().size() - 7));
  expectError([&] { scenarioPlantConfig(scenario::loadScenario(file, {"sim.world.grund.x=1"})); },
              {"talos_plant.yaml", "override 'world.grund.x=1'", "no key 'world.grund'"});
  expectError(
      [&] { scenarioPlantConfig(scenario::loadScenario(file, {"sim.solver.iterations=-3"})); },
      {"talos_plant.yaml", "solver.iterations"});
}

}  // namespace
}  // namespace passid::sim_bridge
