// Issue #20, bad files and bad command lines: every bad value of a scenario, of the files it
// names (controller, plant, robot, URDF) or of a --set is found by `passid run` before any
// service starts: exit code 2 within 2 s, no run folder, and a message naming the real source
// (the file, or the --set argument) and the field, with the nearest known key for a typo.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "integration_util.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kConfig = PASSID_CONFIG_DIR;
const std::string kPassid = std::string(PASSID_SERVICES_DIR) + "/passid";

using Result = passid::itest::Captured;
using passid::itest::runCaptured;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A temporary folder for this test's files, removed at the end.
class BadConfiguration : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("passid_bad_config_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// force_contact.yaml with its relative paths made absolute, `from` replaced by `to` (which
  /// must occur), written to the temporary folder.
  std::string scenarioVariant(const std::string& from, const std::string& to,
                              const std::string& name = "variant.yaml") {
    std::string text = slurp(kConfig + "/scenarios/force_contact.yaml");
    text = std::regex_replace(text, std::regex("\\.\\./"), kConfig + "/");
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in force_contact.yaml";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// `passid run` on a scenario with extra arguments: it must refuse before starting anything.
  void expectRefused(const std::string& scenario, const std::string& extra,
                     const std::vector<std::string>& needles) {
    const fs::path out = dir_ / "run";
    const Result r =
        runCaptured(kPassid + " run " + scenario + " --quiet --out " + out.string() + " " + extra);
    EXPECT_EQ(r.code, 2) << extra << "\n" << r.output;
    EXPECT_LT(r.seconds, 2.0) << "validation took " << r.seconds << " s: " << extra;
    EXPECT_FALSE(fs::exists(out)) << "a run folder was made: a service may have started";
    for (const std::string& n : needles)
      EXPECT_NE(r.output.find(n), std::string::npos)
          << "'" << n << "' is not in the message of " << extra << ":\n"
          << r.output;
    EXPECT_EQ(r.output.find("passid-sim"), std::string::npos) << r.output;
  }

  fs::path dir_;
};

const std::string kForce = kConfig + "/scenarios/force_contact.yaml";

}  // namespace

TEST_F(BadConfiguration, UnknownKeysOnTheCommandLineAreNamedWithTheNearestKnownOne) {
  expectRefused(kForce, "--set bogus_key=1",
                {"--set bogus_key=1", "bogus_key: unknown key", "known: name, duration"});
  expectRefused(
      kForce, "--set controller.tank.e_mx=50",
      {"--set controller.tank.e_mx=50", "tank.e_mx: unknown key", "did you mean 'e_max'?"});
  expectRefused(kForce, "--set monitor.fall_hieght=1",
                {"--set monitor.fall_hieght=1", "did you mean 'fall_height'?"});
  expectRefused(kForce, "--set controller.tasks.posture.kpp=1",
                {"--set controller.tasks.posture.kpp=1", "kpp: unknown key", "did you mean 'kp'?"});
}

TEST_F(BadConfiguration, UnknownKeysInTheFilesAreNamedWithTheirFile) {
  const std::string top = scenarioVariant("duration: 45.0", "duration: 45.0\nduraton: 45.0");
  expectRefused(top, "", {top + ": duraton: unknown key", "did you mean 'duration'?"});
  const std::string tank = scenarioVariant("e_min: 0.1,", "e_mni: 0.1,", "tank.yaml");
  expectRefused(tank, "", {tank + ": tank.e_mni: unknown key", "did you mean 'e_min'?"});
  const std::string monitor =
      scenarioVariant("monitor:\n", "monitor:\n  fall_hieght: 0.5\n", "monitor.yaml");
  expectRefused(monitor, "", {monitor + ": monitor.fall_hieght: unknown key"});
  const std::string loss =
      scenarioVariant("    debounce: 0.05", "    debounse: 0.05", "contact_loss.yaml");
  expectRefused(loss, "", {loss + ": controller.contact_loss.debounse: unknown key"});
}

TEST_F(BadConfiguration, OutOfRangeAndMalformedValuesNameTheirSource) {
  // the configuration ranges are the runtime parameters' (wbc/parameter_ranges.hpp)
  expectRefused(kForce, "--set controller.tasks.posture.kp=1e12",
                {"--set controller.tasks.posture.kp=1e12", ".kp: 1e12 is outside [0, 100000]"});
  expectRefused(kForce, "--set controller.tasks.0.kp=-100",
                {"--set controller.tasks.0.kp=-100", "is outside [0, 100000]"});
  expectRefused(kForce, "--set controller.tank.e_min=-1",
                {"--set controller.tank.e_min=-1", "tank.e_min: -1 is outside"});
  expectRefused(kForce, "--set controller.dt=0", {"--set controller.dt=0", "dt: value 0"});
  expectRefused(kForce, "--set sim.bodies.0.mass=-1",
                {"--set sim.bodies.0.mass=-1", "sim.bodies[0].mass: value -1 must be >= 0"});
  expectRefused(kForce, "--set controller.tasks.com.weight=1e9",
                {"--set controller.tasks.com.weight=1e9", "weight: 1e9 is outside [0, 1e+06]"});
  // in the scenario file: the scenario is named, not the controller file it overrides
  const std::string five = scenarioVariant("e_max: 5.0,", "e_max: five,");
  expectRefused(five, "", {five + ": tank.e_max: 'five' is not a number"});
  const std::string relation = scenarioVariant("e_min: 0.1,", "e_min: 6.0,", "relation.yaml");
  expectRefused(relation, "", {relation + ": tank.e_max", "must be > e_min"});
}

TEST_F(BadConfiguration, ABadFileNamedByTheScenarioIsFoundBeforeAnyServiceStarts) {
  // a robot whose URDF has a link with an infinite mass, named by the scenario and the plant
  const fs::path robot = dir_ / "robot";
  fs::create_directories(robot);
  fs::copy_file(kConfig + "/robots/talos/talos.yaml", robot / "talos.yaml");
  std::string urdf = slurp(kConfig + "/robots/talos/talos.urdf");
  const std::regex first_mass("<mass value=\"[^\"]*\"");
  ASSERT_TRUE(std::regex_search(urdf, first_mass));
  urdf = std::regex_replace(urdf, first_mass, "<mass value=\"inf\"",
                            std::regex_constants::format_first_only);
  std::ofstream((robot / "talos.urdf").string()) << urdf;
  const std::string scenario = scenarioVariant("robot: " + kConfig + "/robots/talos/talos.yaml",
                                               "robot: " + (robot / "talos.yaml").string());
  expectRefused(scenario, "--set sim.robot.model=" + (robot / "talos.yaml").string(),
                {(robot / "talos.urdf").string()});
  // a planner timeline phase with a misspelt key: the plan is made before any service starts
  const std::string phase =
      scenarioVariant("planner:\n", "planner:\n  bogus_phase_key: 1\n", "planner.yaml");
  expectRefused(phase, "", {phase + ": planner.bogus_phase_key: unknown key"});
}

TEST_F(BadConfiguration, EveryShippedScenarioValidatesAndCheckStartsNothing) {
  // the same validation accepts what passid ships; --check stops after it (exit 0)
  for (const auto& entry : fs::directory_iterator(kConfig + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const fs::path out = dir_ / "ok";
    const Result r =
        runCaptured(kPassid + " run " + entry.path().string() + " --check --out " + out.string());
    EXPECT_EQ(r.code, 0) << entry.path() << " was refused:\n" << r.output;
    EXPECT_NE(r.output.find(": valid (scenario, plant, robot, controller, plan)"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out)) << "--check made a run folder";
  }
  // and --check refuses what a run refuses, with the same exit code
  const Result bad = runCaptured(kPassid + " run " + kForce + " --check --set controller.dt=0");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--set controller.dt=0: dt: value 0 must be > 0"), std::string::npos)
      << bad.output;
}
