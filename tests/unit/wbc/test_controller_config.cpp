// buildControllerFromYaml: talos.yaml gives Tables I/II; bad files name the file, field and value.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/wbc/controller_config.hpp"
#include "test_support.hpp"

namespace passid::wbc {
namespace {

using testing::halfSitting;
using testing::talos;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes talos.yaml with the first occurrence of `from` replaced by `to` to a temp file.
class YamlVariants : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("passid_wbc_config_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    base_ = readFile(testing::controllerConfig());
    ASSERT_FALSE(base_.empty());
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  std::string variant(const std::string& from, const std::string& to) {
    std::string text = base_;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in talos.yaml";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write(text);
  }
  std::string write(const std::string& text) {
    const std::string path = (dir_ / ("variant_" + std::to_string(count_++) + ".yaml")).string();
    std::ofstream(path) << text;
    return path;
  }

  /// Loading `path` must raise a ConfigError whose message holds every needle.
  void expectError(const std::string& path, const std::vector<std::string>& needles) {
    try {
      buildControllerFromYaml(talos(), path, halfSitting());
      ADD_FAILURE() << "accepted " << path;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << "no file name in: " << what;
      for (const std::string& n : needles)
        EXPECT_NE(what.find(n), std::string::npos) << "'" << n << "' not in: " << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ConfigError: " << e.what();
    }
  }

  std::filesystem::path dir_;
  std::string base_;
  int count_ = 0;
};

template <typename T>
T* as(MotionTask* task) {
  EXPECT_NE(task, nullptr);
  T* t = dynamic_cast<T*>(task);
  EXPECT_NE(t, nullptr) << (task ? task->name() : "null") << " has the wrong type";
  return t;
}

void expectConstant(const Eigen::VectorXd& x, int size, double value, const std::string& what) {
  EXPECT_EQ(x.size(), size) << what;
  EXPECT_NEAR((x - Eigen::VectorXd::Constant(x.size(), value)).cwiseAbs().maxCoeff(), 0.0, 1e-12)
      << what << ": " << x.transpose();
}

TEST(ControllerConfig, TalosYamlReproducesTablesIAndII) {
  const dynamics::Model& m = talos();
  const Eigen::VectorXd q0 = halfSitting();
  const auto c = buildControllerFromYaml(m, testing::controllerConfig(), q0);
  ASSERT_NE(c, nullptr);

  const ControllerSettings& s = c->settings();
  EXPECT_EQ(s.mode, ControllerMode::Passive);
  EXPECT_EQ(s.contact_mode, ContactMode::Cost);
  EXPECT_DOUBLE_EQ(s.dt, 1e-3);
  EXPECT_DOUBLE_EQ(s.tank.e_max, 5.0);
  EXPECT_DOUBLE_EQ(s.tank.e_min, 0.1);
  EXPECT_DOUBLE_EQ(s.tank.p_low, -1.0);
  EXPECT_DOUBLE_EQ(s.tank.e_init, 3.0);
  EXPECT_DOUBLE_EQ(c->tank().energy(), 3.0);

  // Table I weights, Table II gains.
  ComTask* com = as<ComTask>(c->task("com"));
  ASSERT_NE(com, nullptr);
  EXPECT_DOUBLE_EQ(com->weight(), 50.0);
  expectConstant(com->kp(), 3, 50.0, "com kp");
  expectConstant(com->kd(), 3, 5.0, "com kd");

  SE3Task* waist = as<SE3Task>(c->task("waist"));
  ASSERT_NE(waist, nullptr);
  EXPECT_EQ(waist->frame(), m.requireFrame("base_link"));
  EXPECT_DOUBLE_EQ(waist->weight(), 1.0);
  EXPECT_EQ(waist->dim(), 3);  // orientation only
  expectConstant(waist->kp(), 3, 100.0, "waist kp");
  expectConstant(waist->kd(), 3, 20.0, "waist kd");

  PostureTask* posture = as<PostureTask>(c->task("posture"));
  ASSERT_NE(posture, nullptr);
  EXPECT_DOUBLE_EQ(posture->weight(), 0.1);
  EXPECT_EQ(m.nj, 32);
  expectConstant(posture->kp(), 32, 80.0, "posture kp");
  EXPECT_NEAR((posture->kd().array() - 2.0 * std::sqrt(80.0)).abs().maxCoeff(), 0.0, 1e-4);

  AngularMomentumTask* am = as<AngularMomentumTask>(c->task("angular_momentum"));
  ASSERT_NE(am, nullptr);
  EXPECT_DOUBLE_EQ(am->weight(), 0.02);
  expectConstant(am->kd(), 3, 10.0, "AM gain (eq. 5, stored as kd)");
  expectConstant(am->kp(), 3, 0.0, "AM kp");

  for (const char* name : {"com", "waist", "posture", "angular_momentum"})
    EXPECT_TRUE(c->taskActive(name)) << name;
  for (const char* name : {"left_foot_motion", "right_foot_motion", "hand_motion"}) {
    ASSERT_NE(c->task(name), nullptr) << name;
    EXPECT_FALSE(c->taskActive(name)) << name;
  }
  SE3Task* foot_motion = as<SE3Task>(c->task("left_foot_motion"));
  ASSERT_NE(foot_motion, nullptr);
  EXPECT_DOUBLE_EQ(foot_motion->weight(), 100.0);
  expectConstant(foot_motion->kp(), 6, 100.0, "feet motion kp");
  expectConstant(foot_motion->kd(), 6, 5.0, "feet motion kd");

  for (const char* name : {"left_foot", "right_foot"}) {
    Contact* foot = c->contact(name);
    ASSERT_NE(foot, nullptr) << name;
    EXPECT_EQ(foot->state(), Contact::State::Active) << name;
    EXPECT_DOUBLE_EQ(foot->motionTask().weight(), 100.0);
    expectConstant(foot->motionTask().kp(), 6, 30.0, std::string(name) + " kp");
    expectConstant(foot->motionTask().kd(), 6, 2.0 * std::sqrt(30.0), std::string(name) + " kd");
    EXPECT_DOUBLE_EQ(foot->config().mu, 0.3);
    EXPECT_DOUBLE_EQ(foot->minNormalForce(), 5.0);
    EXPECT_DOUBLE_EQ(foot->maxNormalForce(), 1500.0);
    EXPECT_EQ(foot->numVertices(), 4);
  }
  Contact* hand = c->contact("hand");
  ASSERT_NE(hand, nullptr);
  EXPECT_EQ(hand->state(), Contact::State::Inactive);
  EXPECT_EQ(hand->frame(), m.requireFrame("left_tool_tip_link"));
  EXPECT_DOUBLE_EQ(hand->config().max_normal_force, 100.0);

  ForceTask* force = c->forceTask("hand_force");
  ASSERT_NE(force, nullptr);
  EXPECT_EQ(force->contact(), 2);  // the hand slot
  EXPECT_DOUBLE_EQ(force->weight(), 10.0);
  EXPECT_EQ(force->proportionalGain(), dynamics::Vector6::Constant(10.0));
  EXPECT_EQ(force->integralGain(), dynamics::Vector6::Constant(5.0));
  EXPECT_EQ(force->mask(), (dynamics::Vector6() << 0, 0, 1, 0, 0, 0).finished());

  // References start at q0.
  dynamics::Data d(m);
  dynamics::computeCentroidal(m, d, q0, Eigen::VectorXd::Zero(m.nv));
  dynamics::updateFramePlacements(m, d);
  EXPECT_LT((com->referencePosition() - d.com).norm(), 1e-12);
  EXPECT_LT((waist->referencePlacement().R - d.oMf[waist->frame()].R).norm(), 1e-12);
  EXPECT_EQ(posture->reference(), q0.tail(m.nj));
  const dynamics::SE3& sole = d.oMf[m.requireFrame("left_sole_link")];
  EXPECT_LT((c->contact("left_foot")->motionTask().referencePlacement().p - sole.p).norm(), 1e-12);
}

TEST_F(YamlVariants, UnchangedCopyLoads) {
  EXPECT_NO_THROW(buildControllerFromYaml(talos(), write(base_), halfSitting()));
}

TEST_F(YamlVariants, MissingFile) {
  expectError((dir_ / "no_such_file.yaml").string(), {"cannot open"});
}

TEST_F(YamlVariants, MalformedYaml) {
  expectError(variant("dt: 0.001", "dt: [0.001, {"), {"YAML"});
  expectError(write("mode: passive\n  tasks: - bad\n"), {"YAML"});
}

TEST_F(YamlVariants, UnknownMode) {
  expectError(variant("mode: passive", "mode: aggressive"), {"mode", "'aggressive'"});
  expectError(variant("contact_mode: cost", "contact_mode: glue"), {"contact_mode", "'glue'"});
}

TEST_F(YamlVariants, ThePowerLimitIsAWordOfItsChoice) {
  // tank.power_limit: constant (the default, eq. 28's P_low) | reference (P_low + the references'
  // own draw); another word is named with its field
  EXPECT_EQ(
      buildControllerFromYaml(talos(), write(base_), halfSitting())->settings().tank.power_limit,
      PowerLimit::Constant);
  const auto reference = buildControllerFromYaml(
      talos(), variant("  p_low: -1.0     # W", "  p_low: -1.0\n  power_limit: reference"),
      halfSitting());
  EXPECT_EQ(reference->settings().tank.power_limit, PowerLimit::Reference);
  expectError(variant("  p_low: -1.0     # W", "  p_low: -1.0\n  power_limit: learnt"),
              {"power_limit", "'learnt'"});
}

TEST_F(YamlVariants, NonScalarWhereTextIsExpected) {
  expectError(variant("mode: passive", "mode: [passive, classic]"), {"mode"});
  expectError(variant("type: posture", "type: {a: 1}"), {"tasks[2].type"});
}

TEST_F(YamlVariants, NegativeWeight) {
  expectError(variant("weight: 50.0", "weight: -50.0"), {"tasks[0].weight", "-50"});
  expectError(variant("weight: 100.0        # Table I", "weight: -1.5  # Table I"),
              {"contacts[0].weight", "-1.5"});
  expectError(variant("weight: 10.0               # Table I", "weight: -10.0  # Table I"),
              {"force_tasks[0].weight", "-10"});
}

TEST_F(YamlVariants, NonNumericWeight) {
  expectError(variant("weight: 50.0", "weight: heavy"), {"tasks[0].weight", "heavy"});
}

TEST_F(YamlVariants, NonFiniteGain) {
  expectError(variant("kp: 100.0                  # 3 x", "kp: .nan  # 3 x"),
              {"tasks[1].kp", ".nan"});
  expectError(variant("kp: [50.0, 50.0, 50.0]", "kp: [50.0, .inf, 50.0]"),
              {"tasks[0].kp[1]", ".inf"});
  expectError(variant("kd: 17.8885", "kd: -.inf"), {"tasks[2].kd", "-.inf"});
  expectError(variant("kp: 30.0             # Table II", "kp: .nan  # Table II"),
              {"contacts[0].kp", ".nan"});
  expectError(variant("ki: 5.0", "ki: .nan"), {"force_tasks[0].ki", ".nan"});
}

TEST_F(YamlVariants, NegativeGain) {
  expectError(variant("kp: [50.0, 50.0, 50.0]", "kp: [50.0, 50.0, -50.0]"),
              {"tasks[0].kp[2]", "-50"});
  expectError(variant("kp: 10.0                   # eq. 5", "kp: -10.0  # eq. 5"),
              {"tasks[3].kp", "-10"});
}

TEST_F(YamlVariants, WrongGainListSize) {
  expectError(variant("kd: [5.0, 5.0, 5.0]", "kd: [5.0, 5.0]"), {"tasks[0].kd", "3", "[5.0, 5.0]"});
  expectError(variant("kp: 100.0                  # 3 x", "kp: [1, 2, 3, 4, 5, 6, 7]  # 3 x"),
              {"tasks[1].kp", "6", "[1, 2, 3, 4, 5, 6, 7]"});
  expectError(variant("mask: [0, 0, 0, 1, 1, 1]", "mask: [0, 1]"), {"tasks[1].mask", "[0, 1]"});
}

TEST_F(YamlVariants, UnknownFrame) {
  expectError(variant("frame: base_link", "frame: no_such_link"),
              {"tasks[1].frame", "'no_such_link'"});
  expectError(variant("frame: right_sole_link", "frame: right_shoe"),
              {"contacts[1].frame", "'right_shoe'"});
}

TEST_F(YamlVariants, UnknownTaskType) {
  expectError(variant("type: posture", "type: yoga"), {"tasks[2].type", "'yoga'"});
}

TEST_F(YamlVariants, TankEmaxNotAboveEmin) {
  expectError(variant("e_max: 5.0", "e_max: 0.05"), {"tank.e_max", "0.05"});
  expectError(variant("e_max: 5.0", "e_max: 0.1"), {"tank.e_max", "0.1"});
  expectError(variant("e_min: 0.1", "e_min: -0.1"), {"tank.e_min", "-0.1"});
  expectError(variant("p_low: -1.0", "p_low: 2.0"), {"tank.p_low", "2"});
  expectError(variant("e_init: 3.0", "e_init: 9.0"), {"tank.e_init", "9"});
  expectError(variant("e_max: 5.0", "e_max: .inf"), {"tank.e_max", ".inf"});
}

TEST_F(YamlVariants, BalanceDampingOutOfRange) {
  // D dt <= 0.5 (components/wbc/README.md, "Balance layer"): 500 1/s at dt = 1 ms
  expectError(variant("balance_damping: 100.0", "balance_damping: 600.0"),
              {"balance_damping", "600"});
  expectError(variant("balance_damping: 100.0", "balance_damping: -1.0"),
              {"balance_damping", "-1"});
  expectError(variant("balance_damping: 100.0", "balance_damping: .nan"),
              {"balance_damping", "nan"});
}

TEST_F(YamlVariants, ForceTaskOnUnknownContact) {
  expectError(variant("contact: hand", "contact: right_hand"),
              {"force_tasks[0].contact", "'right_hand'"});
}

TEST_F(YamlVariants, BadContactValues) {
  expectError(variant("mu: 0.3", "mu: -0.3"), {"contacts[0]", "mu", "-0.3"});
  expectError(variant("max_normal_force: 1500.0", "max_normal_force: 1.0"),
              {"contacts[0]", "normal force"});
  expectError(variant("[0.10, 0.069, 0.0], [-0.11", "[0.10, 0.069], [-0.11"),
              {"contacts[0].vertices[0]"});
}

TEST_F(YamlVariants, BadSettings) {
  expectError(variant("dt: 0.001", "dt: 0.0"), {"dt", "0"});
  expectError(variant("dt: 0.001", "dt: fast"), {"dt", "fast"});
  expectError(variant("active: true", "active: maybe"), {"contacts[0].active", "maybe"});
}

TEST_F(YamlVariants, DuplicateNames) {
  // A second task named 'com' would otherwise take the first one's active flag.
  expectError(variant("  - name: waist\n", "  - name: com\n"), {"tasks[1].name", "'com'"});
  expectError(variant("  - name: right_foot\n", "  - name: left_foot\n"),
              {"contacts[1].name", "'left_foot'"});
}

TEST_F(YamlVariants, MissingRequiredField) {
  expectError(variant("    type: posture\n", ""), {"tasks[2].type", "missing"});
  expectError(variant("    frame: base_link\n", ""), {"tasks[1].frame", "missing"});
}

}  // namespace
}  // namespace passid::wbc
