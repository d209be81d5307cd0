// Google Benchmark of one full control step (force-scenario task set) on TALOS in closed loop.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/estimation/base_estimator.hpp"
#include "passid/wbc/controller_config.hpp"
#include "recorded_qp_bench.hpp"
#include "rigid_contact_plant.hpp"
#include "test_support.hpp"

namespace {

using namespace passid;

/// The IMU and feet F/T readings of the plant's state (exact; outside the timed region).
void senseFromState(const dynamics::Model& m, dynamics::Data& d, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& v, estimation::ImuReading& imu,
                    std::array<dynamics::Vector6, 4>& wrenches) {
  dynamics::forwardKinematics(m, d, q, v);
  const int imu_frame = m.requireFrame("imu_link");
  const dynamics::SE3 oMi = dynamics::framePlacement(m, d, imu_frame);
  imu.orientation = Eigen::Quaterniond(oMi.R);
  imu.angular_velocity =
      dynamics::frameVelocity(m, d, imu_frame, dynamics::ReferenceFrame::Local).angular;
  imu.linear_acceleration = oMi.R.transpose() * Eigen::Vector3d(0.0, 0.0, 9.81);
  for (auto& w : wrenches) w << 0.0, 0.0, 450.0, 0.0, 0.0, 0.0;  // both feet loaded
}

/// BM_ControllerStep: state in -> torque out with 2 foot contacts, the hand contact and its
/// force task, CoM (sinusoid), waist, posture, AM, the tank and the QP, after the base
/// estimator (estimator_us; the controller gets its estimate, as with state_source: estimator);
/// the rigid-contact plant closes the loop between measured steps (its time is not counted).
void BM_ControllerStep(benchmark::State& st) {
  const dynamics::Model& m = wbc::testing::talos();
  const Eigen::VectorXd q0 = wbc::testing::halfSitting();
  auto controller = wbc::buildControllerFromYaml(m, wbc::testing::controllerConfig(), q0);
  controller->activateContact("hand", q0);
  controller->setForceTaskActive("hand_force", true);
  wbc::ForceTask& force = *controller->forceTask("hand_force");
  dynamics::Vector6 ref = dynamics::Vector6::Zero();
  ref[2] = 10.0;
  force.setReference(ref);
  auto& com = static_cast<wbc::ComTask&>(*controller->task("com"));
  const dynamics::Vector3 com0 = com.referencePosition();
  // The plant holds the tool tip too, so that the hand contact is a real one.
  wbc::testing::RigidContactPlant plant(
      m, q0, {"left_sole_link", "right_sole_link", "left_tool_tip_link"});

  estimation::BaseEstimator estimator(m, estimation::EstimatorSettings{},
                                      {"left_wrist", "right_wrist", "left_ankle", "right_ankle"});
  estimator.reset(q0);
  dynamics::Data sense_data(m);
  estimation::ImuReading imu;
  std::array<dynamics::Vector6, 4> wrenches;
  Eigen::VectorXd q_est = q0, v_est = Eigen::VectorXd::Zero(m.nv);

  std::vector<double> samples;
  samples.reserve(1 << 20);
  wbc::StepTimings sum;
  double estimator_us = 0.0;
  double iterations = 0.0;
  long k = 0;
  for (auto _ : st) {
    const double t = k * 1e-3;
    const double w = 2.0 * M_PI * 0.5;
    com.setReference(com0 + dynamics::Vector3(0.0, 0.03 * std::sin(w * t), 0.0),
                     dynamics::Vector3(0.0, 0.03 * w * std::cos(w * t), 0.0),
                     dynamics::Vector3(0.0, -0.03 * w * w * std::sin(w * t), 0.0));
    if (k > 0) force.setMeasurement(plant.contactForces().segment<6>(12));
    senseFromState(m, sense_data, plant.q(), plant.v(), imu, wrenches);
    q_est.tail(m.nj) = plant.q().tail(m.nj);
    v_est.tail(m.nj) = plant.v().tail(m.nj);
    const auto a = std::chrono::steady_clock::now();
    estimator.update(t, q_est, v_est, imu, wrenches.data(), 4);
    const auto e = std::chrono::steady_clock::now();
    const wbc::ControllerOutput& out = controller->step(t, q_est, v_est);
    const auto b = std::chrono::steady_clock::now();
    const double us = std::chrono::duration<double, std::micro>(b - a).count();
    estimator_us += std::chrono::duration<double, std::micro>(e - a).count();
    st.SetIterationTime(us * 1e-6);
    samples.push_back(us);
    sum.dynamics_us += out.timings.dynamics_us;
    sum.tank_us += out.timings.tank_us;
    sum.build_us += out.timings.build_us;
    sum.solve_us += out.timings.solve_us;
    iterations += out.qp_iterations;
    if (out.status != wbc::StepStatus::Ok) {
      st.SkipWithError("controller fell back");
      break;
    }
    plant.step(out.tau, 1e-3);
    ++k;
  }
  std::sort(samples.begin(), samples.end());
  const double n = static_cast<double>(std::max<long>(k, 1));
  st.counters["p99_us"] =
      samples.empty() ? 0.0 : samples[static_cast<std::size_t>(0.99 * (samples.size() - 1))];
  st.counters["median_us"] = samples.empty() ? 0.0 : samples[samples.size() / 2];
  st.counters["dynamics_us"] = sum.dynamics_us / n;
  st.counters["tank_us"] = sum.tank_us / n;
  st.counters["build_us"] = sum.build_us / n;
  st.counters["solve_us"] = sum.solve_us / n;
  st.counters["estimator_us"] = estimator_us / n;
  st.counters["qp_iterations"] = iterations / n;
}
BENCHMARK(BM_ControllerStep)->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(3000);

/// 400 consecutive QPs of the controller (force-scenario task set, closed loop), recorded once.
const std::vector<qp::Problem>& recordedQps() {
  static const std::vector<qp::Problem> qps = [] {
    const dynamics::Model& m = wbc::testing::talos();
    const Eigen::VectorXd q0 = wbc::testing::halfSitting();
    auto controller = wbc::buildControllerFromYaml(m, wbc::testing::controllerConfig(), q0);
    controller->activateContact("hand", q0);
    controller->setForceTaskActive("hand_force", true);
    dynamics::Vector6 ref = dynamics::Vector6::Zero();
    ref[2] = 10.0;
    controller->forceTask("hand_force")->setReference(ref);
    wbc::testing::RigidContactPlant plant(
        m, q0, {"left_sole_link", "right_sole_link", "left_tool_tip_link"});
    std::vector<qp::Problem> out;
    for (int k = 0; k < 600; ++k) {
      if (k > 0)
        controller->forceTask("hand_force")->setMeasurement(plant.contactForces().segment<6>(12));
      const wbc::ControllerOutput& o = controller->step(k * 1e-3, plant.q(), plant.v());
      if (k >= 200) out.push_back(controller->lastProblem());
      plant.step(o.tau, 1e-3);
    }
    return out;
  }();
  return qps;
}

/// BM_QpRecorded: the solver on the recorded sequence, warm-started from the previous tick as
/// in the controller (state.range(0) = 1) or cold (0).
void BM_QpRecorded(benchmark::State& st) {
  bench::solveRecordedQps(st, recordedQps());
}
BENCHMARK(BM_QpRecorded)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
