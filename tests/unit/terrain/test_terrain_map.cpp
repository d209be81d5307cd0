// TerrainMap on a real OctoMap octree: heights at voxel boundaries, foot support on flat
// ground, a platform's edge and a tilted box, the .bt round trip, settings and file errors.
#include "passid/planning/terrain_map.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <string>

namespace fs = std::filesystem;
namespace config = passid::config;
namespace planning = passid::planning;
namespace scenario = passid::scenario;

namespace {

constexpr double kExact = 1e-9;
constexpr double kPi = 3.14159265358979323846;

scenario::ScenarioBody box(const std::string& name, const Eigen::Vector3d& size,
                           const Eigen::Vector3d& position,
                           const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity()) {
  scenario::ScenarioBody b;
  b.name = name;
  b.size = size;
  b.position = position;
  b.orientation = orientation;
  return b;
}

// The 5 cm platform: x in [0.5, 1.1], y in [-0.5, 0.5], z in [0, 0.05].
scenario::ScenarioBody platform() {
  return box("platform", {0.6, 1.0, 0.05}, {0.8, 0.0, 0.025});
}

constexpr double kTilt = 10.0 * kPi / 180.0;
// A box pitched by kTilt about y; its top face (normal (sin, 0, cos)) is centred at tiltedTop().
scenario::ScenarioBody tiltedBox() {
  return box("ramp", {0.6, 0.6, 0.1}, {-0.3, 0.0, 0.25},
             Eigen::Quaterniond(Eigen::AngleAxisd(kTilt, Eigen::Vector3d::UnitY())));
}
Eigen::Vector3d tiltedTop() {
  const scenario::ScenarioBody b = tiltedBox();
  return b.position + b.orientation * Eigen::Vector3d(0.0, 0.0, 0.05);
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / kPi;
}

fs::path scratchDir() {
  const fs::path dir =
      fs::temp_directory_path() / ("passid_terrain_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// Runs `f`, expects a ScenarioError whose message holds every one of `parts`.
void expectError(const std::function<void()>& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no ScenarioError thrown";
  } catch (const scenario::ScenarioError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

config::Node yaml(const std::string& text) {
  return config::Node::parse(text, "scene.yaml", "planner.terrain");
}

}  // namespace

TEST(TerrainMap, FlatGroundIsAtZeroWithUpNormal) {
  const planning::TerrainMap map = planning::TerrainMap::build(planning::TerrainSettings{}, {});
  EXPECT_DOUBLE_EQ(map.resolution(), 0.01);
  EXPECT_TRUE(map.extentMin().isApprox(Eigen::Vector3d(-1.0, -1.0, -0.02), kExact));
  EXPECT_TRUE(map.extentMax().isApprox(Eigen::Vector3d(2.5, 1.0, 0.0), kExact));
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {0.333, -0.71}, {-0.995, 0.995}, {2.49, 0.0}}) {
    planning::TerrainMap::Surface s;
    ASSERT_TRUE(map.surfaceAt(x, y, s)) << x << " " << y;
    EXPECT_NEAR(s.height, 0.0, kExact);
    EXPECT_NEAR((s.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, kExact);
  }
  planning::TerrainMap::Support sup;
  ASSERT_TRUE(map.supportAt(0.2, 0.1, 0.7, 0.1, 0.065, sup));
  EXPECT_NEAR(sup.height, 0.0, kExact);
  EXPECT_TRUE(sup.flat);
  EXPECT_NEAR(sup.height_spread, 0.0, kExact);
  EXPECT_NEAR((sup.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, kExact);
}

TEST(TerrainMap, PlatformIsFiveCentimetresHighAndGroundBesideIt) {
  const planning::TerrainMap map =
      planning::TerrainMap::build(planning::TerrainSettings{}, {platform()});
  planning::TerrainMap::Surface s;
  for (const auto& [x, y] : {std::pair{0.8, 0.0}, {0.505, 0.495}, {1.095, -0.495}}) {
    ASSERT_TRUE(map.surfaceAt(x, y, s));
    EXPECT_NEAR(s.height, 0.05, kExact) << x << " " << y;
  }
  ASSERT_TRUE(map.surfaceAt(0.8, 0.0, s));
  EXPECT_NEAR((s.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, kExact);
  for (const auto& [x, y] : {std::pair{0.3, 0.0}, {0.495, 0.0}, {1.105, 0.0}, {0.8, 0.505}}) {
    ASSERT_TRUE(map.surfaceAt(x, y, s));
    EXPECT_NEAR(s.height, 0.0, kExact) << x << " " << y;
  }
  EXPECT_NEAR(map.extentMax().z(), 0.05, kExact);

  planning::TerrainMap::Support sup;
  ASSERT_TRUE(map.supportAt(0.8, 0.1, 0.4, 0.1, 0.065, sup));
  EXPECT_NEAR(sup.height, 0.05, kExact);
  EXPECT_TRUE(sup.flat);
  EXPECT_NEAR(sup.height_spread, 0.0, kExact);
  EXPECT_LT(angleDeg(sup.normal, Eigen::Vector3d::UnitZ()), 1e-6);
}

TEST(TerrainMap, SoleStraddlingThePlatformEdgeIsNotFlat) {
  const planning::TerrainMap map =
      planning::TerrainMap::build(planning::TerrainSettings{}, {platform()});
  planning::TerrainMap::Support sup;
  // Across the x = 0.5 edge (sole along x) and across the y = 0.5 edge (sole turned 90 deg).
  ASSERT_TRUE(map.supportAt(0.5, 0.0, 0.0, 0.1, 0.065, sup));
  EXPECT_FALSE(sup.flat);
  EXPECT_NEAR(sup.height_spread, 0.05, kExact);
  EXPECT_NEAR(sup.height, 0.05, kExact);  // the sole rests on the platform's edge
  EXPECT_GT(sup.normal.z(), 0.0);
  EXPECT_NEAR(sup.normal.norm(), 1.0, kExact);
  ASSERT_TRUE(map.supportAt(0.8, 0.5, kPi / 2, 0.1, 0.065, sup));
  EXPECT_FALSE(sup.flat);
  EXPECT_NEAR(sup.height_spread, 0.05, kExact);
  // A generous tolerance accepts the same step.
  ASSERT_TRUE(map.supportAt(0.5, 0.0, 0.0, 0.1, 0.065, sup, 0.06));
  EXPECT_TRUE(sup.flat);
}

TEST(TerrainMap, TiltedBoxGivesItsNormal) {
  const planning::TerrainMap map =
      planning::TerrainMap::build(planning::TerrainSettings{}, {tiltedBox()});
  const Eigen::Vector3d expected(std::sin(kTilt), 0.0, std::cos(kTilt));
  const Eigen::Vector3d top = tiltedTop();
  for (double yaw : {0.0, 0.5, -1.2}) {
    planning::TerrainMap::Support sup;
    ASSERT_TRUE(map.supportAt(top.x(), top.y(), yaw, 0.1, 0.065, sup));
    EXPECT_LT(angleDeg(sup.normal, expected), 2.0)
        << "yaw " << yaw << ": " << sup.normal.transpose();
    EXPECT_NEAR(sup.normal.norm(), 1.0, kExact);
    EXPECT_FALSE(sup.flat);  // the slope spans more than 5 mm across the sole
    // Highest point of the sole on the face: the heights are voxel tops, within one voxel.
    const double rise =
        std::tan(kTilt) * (0.1 * std::abs(std::cos(yaw)) + 0.065 * std::abs(std::sin(yaw)));
    EXPECT_NEAR(sup.height, top.z() + rise, 0.015) << "yaw " << yaw;
  }
  planning::TerrainMap::Surface s;
  ASSERT_TRUE(map.surfaceAt(top.x(), top.y(), s));
  EXPECT_NEAR(s.height, top.z(), 0.015);
  EXPECT_LT(angleDeg(s.normal, expected), 4.0) << s.normal.transpose();  // +-5 cm fit
  EXPECT_NEAR(std::remainder(s.height, 0.01), 0.0, kExact);  // quantised to the resolution
}

TEST(TerrainMap, HeightsAreQuantisedToTheResolution) {
  planning::TerrainSettings coarse;
  coarse.resolution = 0.02;
  // A face between voxel boundaries reads as the top of the last voxel whose centre is inside.
  const planning::TerrainMap map =
      planning::TerrainMap::build(coarse, {box("a", {0.2, 0.2, 0.03}, {0.0, 0.0, 0.015}),
                                           box("b", {0.2, 0.2, 0.029}, {0.5, 0.0, 0.0145})});
  planning::TerrainMap::Surface s;
  ASSERT_TRUE(map.surfaceAt(0.0, 0.0, s));
  EXPECT_NEAR(s.height, 0.04, kExact);
  ASSERT_TRUE(map.surfaceAt(0.5, 0.0, s));
  EXPECT_NEAR(s.height, 0.02, kExact);
}

TEST(TerrainMap, SaveThenLoadGivesTheSameMap) {
  const fs::path dir = scratchDir();
  const std::string bt = (dir / "saved.bt").string();
  planning::TerrainSettings settings;
  settings.save_bt = (dir / "built.bt").string();
  const planning::TerrainMap map = planning::TerrainMap::build(settings, {platform(), tiltedBox()});
  ASSERT_TRUE(fs::exists(settings.save_bt));
  map.save(bt);
  const planning::TerrainMap loaded = planning::TerrainMap::load(bt);
  planning::TerrainSettings from_file;
  from_file.bt_file = settings.save_bt;
  const planning::TerrainMap rebuilt =
      planning::TerrainMap::build(from_file, {});  // bodies not used

  for (const planning::TerrainMap* other : {&loaded, &rebuilt}) {
    EXPECT_DOUBLE_EQ(other->resolution(), map.resolution());
    EXPECT_TRUE(other->extentMin().isApprox(map.extentMin(), kExact));
    EXPECT_TRUE(other->extentMax().isApprox(map.extentMax(), kExact));
    int compared = 0;
    for (double x = -0.995; x < 2.5; x += 0.0137)
      for (double y = -0.995; y < 1.0; y += 0.0211) {
        planning::TerrainMap::Surface a, b;
        ASSERT_TRUE(map.surfaceAt(x, y, a));
        ASSERT_TRUE(other->surfaceAt(x, y, b));
        ASSERT_EQ(a.height, b.height) << x << " " << y;
        ASSERT_EQ(a.normal, b.normal) << x << " " << y;
        ++compared;
      }
    EXPECT_GT(compared, 20000);
    planning::TerrainMap::Support a, b;
    ASSERT_TRUE(map.supportAt(0.5, 0.0, 0.2, 0.1, 0.065, a));
    ASSERT_TRUE(other->supportAt(0.5, 0.0, 0.2, 0.1, 0.065, b));
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.height_spread, b.height_spread);
    EXPECT_EQ(a.normal, b.normal);
  }
  fs::remove_all(dir);
}

TEST(TerrainMap, OutsideTheExtentIsFalse) {
  const planning::TerrainMap map =
      planning::TerrainMap::build(planning::TerrainSettings{}, {platform()});
  planning::TerrainMap::Surface s;
  EXPECT_FALSE(map.surfaceAt(2.5, 0.0, s));
  EXPECT_FALSE(map.surfaceAt(3.0, 0.0, s));
  EXPECT_FALSE(map.surfaceAt(0.0, -1.01, s));
  EXPECT_FALSE(map.surfaceAt(0.0, 1.5, s));
  EXPECT_FALSE(map.surfaceAt(NAN, 0.0, s));
  EXPECT_TRUE(map.surfaceAt(2.499, 0.999, s));
  planning::TerrainMap::Support sup;
  EXPECT_FALSE(map.supportAt(2.45, 0.0, 0.0, 0.1, 0.065, sup));  // the toe is beyond x = 2.5
  EXPECT_FALSE(map.supportAt(0.0, 0.97, kPi / 2, 0.1, 0.065, sup));
  EXPECT_TRUE(map.supportAt(2.35, 0.0, 0.0, 0.1, 0.065, sup));
  EXPECT_THROW(map.supportAt(0.0, 0.0, 0.0, -0.1, 0.065, sup), std::invalid_argument);
  EXPECT_THROW(map.supportAt(0.0, 0.0, 0.0, 0.1, 0.065, sup, NAN), std::invalid_argument);

  const planning::TerrainMap empty;
  EXPECT_EQ(empty.resolution(), 0.0);
  EXPECT_FALSE(empty.surfaceAt(0.0, 0.0, s));
  EXPECT_FALSE(empty.supportAt(0.0, 0.0, 0.0, 0.1, 0.065, sup));
  expectError([&] { empty.save((scratchDir() / "empty.bt").string()); }, {"empty.bt"});
  fs::remove_all(scratchDir());
}

TEST(TerrainMap, BoxesAreClippedToTheExtent) {
  planning::TerrainSettings settings;
  settings.max.z() = 0.2;
  // Half beyond x = 2.5 and taller than the extent's top (z up to 0.3).
  const planning::TerrainMap map =
      planning::TerrainMap::build(settings, {box("wall", {0.4, 0.2, 0.3}, {2.5, 0.0, 0.15})});
  planning::TerrainMap::Surface s;
  ASSERT_TRUE(map.surfaceAt(2.4, 0.0, s));
  EXPECT_NEAR(s.height, 0.2, kExact);
  EXPECT_FALSE(map.surfaceAt(2.6, 0.0, s));
  EXPECT_TRUE(map.extentMax().isApprox(Eigen::Vector3d(2.5, 1.0, 0.2), kExact));
}

TEST(TerrainMap, BadSettingsAndBodiesThrow) {
  planning::TerrainSettings bad;
  bad.resolution = 0.0;
  expectError([&] { planning::TerrainMap::build(bad, {}); }, {"resolution", "0"});
  bad = {};
  bad.min.x() = 3.0;
  expectError([&] { planning::TerrainMap::build(bad, {}); }, {"min", "3", "on x"});
  expectError(
      [&] {
        planning::TerrainMap::build({}, {box("flat", {0.5, 0.0, 0.1}, {0.0, 0.0, 0.0})});
      },
      {"flat", "size"});
}

TEST(TerrainMap, LoadOfAMissingOrGarbageFileNamesIt) {
  const fs::path dir = scratchDir();
  const std::string missing = (dir / "nowhere.bt").string();
  expectError([&] { planning::TerrainMap::load(missing); }, {missing});
  const std::string garbage = (dir / "garbage.bt").string();
  std::ofstream(garbage) << "this is not an octree\n1 2 3\n";
  expectError([&] { planning::TerrainMap::load(garbage); }, {garbage, "not an OctoMap"});
  const std::string empty = (dir / "empty.bt").string();
  std::ofstream(empty).close();
  expectError([&] { planning::TerrainMap::load(empty); }, {empty});
  expectError([&] { planning::TerrainMap::load(dir.string()); }, {dir.string()});  // a folder
  planning::TerrainSettings settings;
  settings.bt_file = garbage;
  expectError([&] { planning::TerrainMap::build(settings, {platform()}); }, {garbage});
  fs::remove_all(dir);
}

TEST(TerrainSettings, ParsesEveryKeyAndResolvesPaths) {
  const fs::path dir = scratchDir();
  std::ofstream(dir / "terrain.bt") << "x";
  const planning::TerrainSettings s = planning::parseTerrainSettings(
      yaml("{min: [-0.5, -0.6, -0.1], max: [3, 0.7, 1], resolution: 0.02, bt_file: terrain.bt, "
           "save_bt: out/saved.bt}"),
      dir.string());
  EXPECT_EQ(s.min, Eigen::Vector3d(-0.5, -0.6, -0.1));
  EXPECT_EQ(s.max, Eigen::Vector3d(3.0, 0.7, 1.0));
  EXPECT_EQ(s.resolution, 0.02);
  EXPECT_EQ(fs::path(s.bt_file), fs::weakly_canonical(dir / "terrain.bt"));
  EXPECT_EQ(fs::path(s.save_bt), fs::weakly_canonical(dir / "out/saved.bt"));

  const planning::TerrainSettings defaults = planning::parseTerrainSettings(config::Node(), "/");
  EXPECT_EQ(defaults.min, planning::TerrainSettings{}.min);
  EXPECT_EQ(defaults.max, planning::TerrainSettings{}.max);
  EXPECT_EQ(defaults.resolution, 0.01);
  EXPECT_TRUE(defaults.bt_file.empty());
  EXPECT_TRUE(defaults.save_bt.empty());
  const planning::TerrainSettings partial =
      planning::parseTerrainSettings(yaml("{resolution: 0.05, save_bt: /tmp/a.bt}"), "/");
  EXPECT_EQ(partial.resolution, 0.05);
  EXPECT_EQ(partial.max, planning::TerrainSettings{}.max);
  EXPECT_EQ(partial.save_bt, "/tmp/a.bt");
  fs::remove_all(dir);
}

TEST(TerrainSettings, ErrorsNameTheFileTheFieldAndTheValue) {
  auto parse = [](const std::string& text) {
    return [text] { planning::parseTerrainSettings(yaml(text), "/nonexistent"); };
  };
  expectError(parse("{resolution: 0}"), {"scene.yaml", "planner.terrain.resolution", "0"});
  expectError(parse("{resolution: -0.01}"), {"planner.terrain.resolution", "-0.01"});
  expectError(parse("{resolution: .nan}"), {"planner.terrain.resolution", ".nan", "finite"});
  expectError(parse("{resolution: fine}"), {"planner.terrain.resolution", "fine"});
  expectError(parse("{min: [0, 0]}"), {"scene.yaml", "planner.terrain.min", "[0, 0]"});
  expectError(parse("{max: 2}"), {"planner.terrain.max", "2"});
  expectError(parse("{max: [2, abc, 1]}"), {"planner.terrain.max[1]", "abc"});
  expectError(parse("{max: [2, .inf, 1]}"), {"planner.terrain.max[1]", ".inf"});
  expectError(parse("{min: [0, 0, 0], max: [1, 1, 0]}"),
              {"planner.terrain.min", "[0, 0, 0]", "[1, 1, 0]", "on z"});
  expectError(parse("{resolution: 0.001, max: [30, 1, 40]}"), {"planner.terrain.max", "40"});
  expectError(parse("{resolution: 0.0001, max: [2, 1, 1]}"),
              {"planner.terrain.resolution", "0.0001", "columns"});
  expectError(parse("{bt_file: nowhere.bt}"),
              {"planner.terrain.bt_file", "/nonexistent/nowhere.bt"});
  expectError(parse("{resolutoin: 0.02}"), {"planner.terrain.resolutoin", "unknown"});
  expectError(parse("[1, 2]"), {"scene.yaml", "planner.terrain", "not a map"});
}

TEST(TerrainMap, BuildTimeOfTheDefaultExtent) {
  // 3.5 x 2 m at 1 cm with the platform and the tilted box: reported, not asserted.
  const auto t0 = std::chrono::steady_clock::now();
  const planning::TerrainMap map =
      planning::TerrainMap::build(planning::TerrainSettings{}, {platform(), tiltedBox()});
  const auto t1 = std::chrono::steady_clock::now();
  int n = 0;
  planning::TerrainMap::Support sup;
  for (int k = 0; k < 310; ++k) n += map.supportAt(-0.8 + 0.01 * k, 0.1, 0.3, 0.1, 0.065, sup);
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_EQ(n, 310);
  const double build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double support_us = std::chrono::duration<double, std::micro>(t2 - t1).count() / n;
  std::cout << "build " << build_ms << " ms, supportAt " << support_us << " us/call\n";
  RecordProperty("build_ms", std::to_string(build_ms));
}
