// estimation::BaseEstimator on the real plant: the controller runs on the ground truth, the
// estimator beside it reads only the sensor fields (the base of its input is NaN), and its
// estimate is held against the plant's ground truth while standing and walking, on the ideal
// plant and on the hardware profile; contact hysteresis, the unsupported drift, bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "passid/config/error.hpp"
#include "passid/control/control_cycle.hpp"
#include "passid/estimation/base_estimator.hpp"
#include "passid/inprocess/run_inprocess.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"

namespace passid::estimation {
namespace {

const std::string kScenarios = std::string(PASSID_CONFIG_DIR) + "/scenarios/";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Errors {
  double position_rms = 0.0, position_max = 0.0, orientation_max = 0.0, velocity_rms = 0.0,
         angular_velocity_max = 0.0;
  int samples = 0, single_support = 0, right_swing_seen = 0;
  bool fell = false;
};

std::vector<std::string> sensorNames(const sim_bridge::Plant& plant) {
  std::vector<std::string> names;
  for (const auto& ft : plant.config().force_torque) names.push_back(ft.name);
  return names;
}

/// Runs `scenario` for `duration` s with the controller on the ground truth and the estimator
/// beside it; errors of the estimate after `settle` s.
Errors track(const std::string& file, std::vector<std::string> overrides, double duration,
             double settle = 0.0) {
  overrides.push_back("controller.state_source=ground_truth");
  const scenario::Scenario s = scenario::loadScenario(kScenarios + file, overrides);
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  inprocess::Prepared p = inprocess::prepare(s, plant);
  control::ControlCycle& cycle = *p.cycle;
  EXPECT_EQ(cycle.estimator(), nullptr);
  BaseEstimator estimator(plant.model(), EstimatorSettings{}, sensorNames(plant));
  estimator.reset(plant.q());
  control::PlantState& st = cycle.state();
  control::PlantState sensed = st;
  Errors e;
  double pos_acc = 0.0, vel_acc = 0.0;
  while (plant.time() < duration) {
    inprocess::readPlantState(plant, st);
    sensed = st;
    sensed.q.head<7>().setConstant(kNaN);  // the estimator never sees the ground truth
    sensed.v.head<6>().setConstant(kNaN);
    EXPECT_TRUE(estimator.update(sensed.t, sensed.q, sensed.v, sensed.imu, sensed.wrenches.data(),
                                 sensed.n_wrenches));
    if (st.t >= settle) {
      const Eigen::Quaterniond qt(st.q[6], st.q[3], st.q[4], st.q[5]);
      const Eigen::Quaterniond qe(sensed.q[6], sensed.q[3], sensed.q[4], sensed.q[5]);
      const double dp = (sensed.q.head<3>() - st.q.head<3>()).norm();
      const double dv =
          (qe * Eigen::Vector3d(sensed.v.head<3>()) - qt * Eigen::Vector3d(st.v.head<3>())).norm();
      pos_acc += dp * dp;
      vel_acc += dv * dv;
      e.position_max = std::max(e.position_max, dp);
      e.orientation_max = std::max(e.orientation_max, qt.angularDistance(qe));
      e.angular_velocity_max =
          std::max(e.angular_velocity_max, (sensed.v.segment<3>(3) - st.v.segment<3>(3)).norm());
      e.single_support += estimator.contactCount() == 1 ? 1 : 0;
      e.right_swing_seen += (estimator.inContact(0) && !estimator.inContact(1)) ? 1 : 0;
      ++e.samples;
    }
    const wbc::ControllerOutput& out = cycle.update(st);
    plant.step(out.tau);
    if (plant.fallen()) {
      e.fell = true;
      break;
    }
  }
  e.position_rms = std::sqrt(pos_acc / std::max(1, e.samples));
  e.velocity_rms = std::sqrt(vel_acc / std::max(1, e.samples));
  return e;
}

TEST(BaseEstimator, StandingOnTheIdealPlantItFollowsTheGroundTruth) {
  // the force scenario's first 3 s: the hand reaches the wall, both feet down
  const Errors e = track("force_contact.yaml", {}, 3.0);
  ASSERT_FALSE(e.fell);
  EXPECT_LT(e.position_max, 2e-3);
  EXPECT_LT(e.orientation_max, 1e-6);  // the ideal IMU through the torso joints
  EXPECT_LT(e.angular_velocity_max, 1e-6);
  EXPECT_LT(e.velocity_rms, 5e-3);
  EXPECT_EQ(e.single_support, 0);
}

TEST(BaseEstimator, WalkingOnTheIdealPlantItStaysWithinACentimetre) {
  // 6 s of walk_20cm: shift, two steps; the stance foot's anchor carries the estimate
  const Errors e = track("walk_20cm.yaml", {}, 6.0);
  ASSERT_FALSE(e.fell);
  EXPECT_GT(e.single_support, 1000);  // the swing phases were seen as single support
  EXPECT_GT(e.right_swing_seen, 500);
  EXPECT_LT(e.position_rms, 1e-2);
  EXPECT_LT(e.velocity_rms, 3e-2);
  EXPECT_LT(e.orientation_max, 1e-6);
}

TEST(BaseEstimator, SteppingUpThePlatformItStaysWithinACentimetre) {
  // walk_platform.yaml: two steps up a 5 cm platform (touch-downs on a higher ground)
  const Errors e = track("walk_platform.yaml", {}, 8.0);
  ASSERT_FALSE(e.fell);
  EXPECT_LT(e.position_rms, 1e-2);
  EXPECT_LT(e.position_max, 1e-2);
}

TEST(BaseEstimator, WalkingOnTheHardwareProfileItStaysWithinACentimetre) {
  // 19-bit encoders, differentiated velocities, IMU and F/T noise and bias (talos_plant_hw.yaml)
  const Errors e = track("walk_20cm.yaml", {"sim.config=../sim/talos_plant_hw.yaml"}, 6.0);
  ASSERT_FALSE(e.fell);
  EXPECT_GT(e.single_support, 1000);
  EXPECT_LT(e.position_rms, 1e-2);
  EXPECT_LT(e.velocity_rms, 5e-2);
  EXPECT_LT(e.orientation_max, 2e-2);  // the IMU's attitude noise (2 mrad per axis)
}

/// A plant at half-sitting, its sensors, and an estimator on them.
struct Standing {
  scenario::Scenario s = scenario::loadScenario(kScenarios + "force_contact.yaml");
  sim_bridge::Plant plant{sim_bridge::scenarioPlantConfig(s)};
  BaseEstimator estimator{plant.model(), EstimatorSettings{}, sensorNames(plant)};
  control::PlantState st;
  Standing() {
    st.q = plant.q();
    st.v = plant.v();
    estimator.reset(plant.q());
    plant.step(Eigen::VectorXd::Zero(plant.model().nj));  // the sensors' first readings
    inprocess::readPlantState(plant, st);
  }
  bool update(double t) {
    return estimator.update(t, st.q, st.v, st.imu, st.wrenches.data(), st.n_wrenches);
  }
};

TEST(BaseEstimator, WithNoFootInContactItIntegratesTheAccelerometerAndSaysSo) {
  Standing r;
  ASSERT_TRUE(r.update(0.0));
  EXPECT_EQ(r.estimator.contactCount(), 2);
  const double z0 = r.st.q[2];
  // lifted off: no normal force, the accelerometer reads free fall (zero specific force)
  for (auto& w : r.st.wrenches) w.setZero();
  r.st.imu.linear_acceleration.setZero();
  for (int k = 1; k <= 100; ++k) ASSERT_TRUE(r.update(0.001 * k));
  EXPECT_EQ(r.estimator.contactCount(), 0);
  EXPECT_NEAR(r.estimator.unsupportedTime(), 0.1, 1e-9);
  EXPECT_NEAR(r.st.q[2] - z0, -0.5 * 9.81 * 0.1 * 0.1, 2e-3);  // ballistic
  EXPECT_NEAR(r.st.v[2], -9.81 * 0.1, 2e-2);                   // base frame ~ world (upright)
}

// A step longer than stream_gap is a hole in the state stream: one accelerometer sample is not
// integrated over it (no dead reckoning); with a larger stream_gap the same step is integrated.
TEST(BaseEstimator, AHoleInTheStreamIsNotDeadReckonedOnOneAccelerometerSample) {
  for (const double stream_gap : {0.02, 1.0}) {
    Standing r;
    EstimatorSettings settings;
    settings.stream_gap = stream_gap;
    BaseEstimator estimator{r.plant.model(), settings, sensorNames(r.plant)};
    estimator.reset(r.plant.q());
    for (auto& w : r.st.wrenches) w.setZero();  // no foot in contact: nothing to blend in
    r.st.imu.linear_acceleration.setZero();     // free fall, as read by the accelerometer
    ASSERT_TRUE(
        estimator.update(0.0, r.st.q, r.st.v, r.st.imu, r.st.wrenches.data(), r.st.n_wrenches));
    const double z0 = r.st.q[2], vz0 = r.st.v[2];
    ASSERT_TRUE(
        estimator.update(0.2, r.st.q, r.st.v, r.st.imu, r.st.wrenches.data(), r.st.n_wrenches));
    if (stream_gap < 0.2) {  // a hole: the base moves on at its velocity, nothing more
      EXPECT_NEAR(r.st.q[2] - z0, vz0 * 0.2, 1e-4) << "dead-reckoned over a hole";  // not 0.196 m
      EXPECT_NEAR(r.st.v[2], vz0, 1e-3);                                            // not 1.96 m/s
    } else {  // a step: ballistic
      EXPECT_NEAR(r.st.q[2] - z0, vz0 * 0.2 - 0.5 * 9.81 * 0.2 * 0.2, 5e-3);
    }
  }
}

TEST(BaseEstimator, ContactFollowsTheNormalForceWithHysteresis) {
  Standing r;
  ASSERT_TRUE(r.update(0.0));
  const int right = 1;
  const std::size_t sensor = 3;  // right_ankle
  ASSERT_EQ(r.plant.config().force_torque[sensor].name, "right_ankle");
  r.st.wrenches[sensor][2] = 45.0;  // between off (30 N) and on (60 N): still in contact
  ASSERT_TRUE(r.update(0.001));
  EXPECT_TRUE(r.estimator.inContact(right));
  r.st.wrenches[sensor][2] = 20.0;  // below off: lifted
  ASSERT_TRUE(r.update(0.002));
  EXPECT_FALSE(r.estimator.inContact(right));
  r.st.wrenches[sensor][2] = 45.0;  // back between: still lifted
  ASSERT_TRUE(r.update(0.003));
  EXPECT_FALSE(r.estimator.inContact(right));
  r.st.wrenches[sensor][2] = 300.0;  // above on: touched down
  ASSERT_TRUE(r.update(0.004));
  EXPECT_TRUE(r.estimator.inContact(right));
}

TEST(BaseEstimator, ANonFiniteSensorGivesANaNBaseAndFalse) {
  Standing r;
  r.st.imu.angular_velocity[1] = kNaN;
  EXPECT_FALSE(r.update(0.0));
  EXPECT_TRUE(std::isnan(r.st.q[0]));
  EXPECT_TRUE(std::isnan(r.st.v[3]));
  Standing w;
  w.st.wrenches[2][2] = kNaN;  // left_ankle
  EXPECT_FALSE(w.update(0.0));
}

TEST(EstimatorSettings, BadValuesNameTheirField) {
  const auto parse = [](const std::string& text) {
    return EstimatorSettings::fromConfig(config::Node::parse(text, "controller.yaml", "estimator"));
  };
  const EstimatorSettings all = parse(
      "{imu_frame: torso_imu, contact_force_on: 80, contact_force_off: 40, anchor_settle_time: 0.2,"
      " velocity_crossover: 8, position_crossover: 2, gravity: [0, 0, -9.8]}");
  EXPECT_EQ(all.imu_frame, "torso_imu");
  EXPECT_DOUBLE_EQ(all.contact_force_on, 80.0);
  EXPECT_DOUBLE_EQ(all.contact_force_off, 40.0);
  EXPECT_DOUBLE_EQ(all.anchor_settle_time, 0.2);
  EXPECT_DOUBLE_EQ(all.velocity_crossover, 8.0);
  EXPECT_DOUBLE_EQ(all.position_crossover, 2.0);
  EXPECT_DOUBLE_EQ(all.gravity.z(), -9.8);
  const EstimatorSettings one_foot = parse("{feet: [{sensor: a, frame: b}]}");
  ASSERT_EQ(one_foot.feet.size(), 1u);
  EXPECT_EQ(one_foot.feet[0].sensor, "a");
  EXPECT_EQ(one_foot.feet[0].frame, "b");
  try {
    parse("{contact_force_on: 50, contact_force_off: 80}");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("estimator.contact_force_off"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse("{velocity_crossover: -1}"), config::ConfigError);
  EXPECT_THROW(parse("{position_crossover: .nan}"), config::ConfigError);
  EXPECT_THROW(parse("{typo: 1}"), config::ConfigError);
  EXPECT_THROW(parse("{feet: []}"), config::ConfigError);
}

TEST(BaseEstimator, AFrameOrSensorTheRobotLacksIsNamed) {
  Standing r;
  EstimatorSettings s;
  s.feet[0].sensor = "left_knee";
  try {
    BaseEstimator e(r.plant.model(), s, sensorNames(r.plant));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("left_knee"), std::string::npos);
  }
  s = EstimatorSettings{};
  s.imu_frame = "no_imu";
  EXPECT_THROW(BaseEstimator(r.plant.model(), s, sensorNames(r.plant)), std::runtime_error);
}

}  // namespace
}  // namespace passid::estimation
