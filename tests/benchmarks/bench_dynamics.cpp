// Google Benchmark of the rigid-body algorithms on TALOS (issue targets: RNEA, CRBA, the cycle).
#include <benchmark/benchmark.h>

#include <random>

#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/forward_dynamics.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/rnea.hpp"
#include "passid/dynamics/urdf_loader.hpp"

namespace {

using namespace passid::dynamics;

const Model& talos() {
  static const Model model =
      buildModelFromUrdfFile(std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf");
  return model;
}

/// A pool of random states, cycled through so that no result can be cached.
struct States {
  static constexpr int kCount = 64;
  std::vector<Eigen::VectorXd> q, v, a;
  States() {
    const Model& m = talos();
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int k = 0; k < kCount; ++k) {
      Eigen::VectorXd qk = neutralConfiguration(m);
      Eigen::VectorXd dq(m.nv);
      for (int i = 0; i < m.nv; ++i) dq[i] = 0.5 * n(rng);
      integrate(m, neutralConfiguration(m), dq, 1.0, qk);
      q.push_back(qk);
      Eigen::VectorXd vk(m.nv), ak(m.nv);
      for (int i = 0; i < m.nv; ++i) vk[i] = n(rng), ak[i] = n(rng);
      v.push_back(vk);
      a.push_back(ak);
    }
  }
};

const States& states() {
  static const States s;
  return s;
}

const char* kControllerFrames[] = {"left_sole_link",     "right_sole_link", "wrist_left_ft_link",
                                   "left_tool_tip_link", "base_link",       "torso_2_link"};

void BM_Rnea(benchmark::State& st) {
  const Model& m = talos();
  Data d(m);
  const States& s = states();
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(rnea(m, d, s.q[k], s.v[k], s.a[k]).data());
    k = (k + 1) % States::kCount;
  }
}
BENCHMARK(BM_Rnea);

void BM_NonLinearEffects(benchmark::State& st) {
  const Model& m = talos();
  Data d(m);
  const States& s = states();
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(nonLinearEffects(m, d, s.q[k], s.v[k]).data());
    k = (k + 1) % States::kCount;
  }
}
BENCHMARK(BM_NonLinearEffects);

void BM_Crba(benchmark::State& st) {
  const Model& m = talos();
  Data d(m);
  const States& s = states();
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(crba(m, d, s.q[k]).data());
    k = (k + 1) % States::kCount;
  }
}
BENCHMARK(BM_Crba);

void BM_ForwardDynamics(benchmark::State& st) {
  const Model& m = talos();
  Data d(m);
  const States& s = states();
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(forwardDynamics(m, d, s.q[k], s.v[k], s.a[k]).data());
    k = (k + 1) % States::kCount;
  }
}
BENCHMARK(BM_ForwardDynamics);

/// Six frame Jacobians (LOCAL) and their drifts, after forward kinematics and joint Jacobians.
void BM_FrameJacobians(benchmark::State& st) {
  const Model& m = talos();
  Data d(m);
  const States& s = states();
  std::vector<int> frames;
  for (const char* f : kControllerFrames) frames.push_back(m.requireFrame(f));
  Matrix6X J(6, m.nv);
  int k = 0;
  for (auto _ : st) {
    forwardKinematics(m, d, s.q[k], s.v[k]);
    computeJointJacobians(m, d);
    for (int f : frames) {
      frameJacobian(m, d, f, ReferenceFrame::Local, J);
      benchmark::DoNotOptimize(J.data());
      Motion drift = frameDrift(m, d, f, ReferenceFrame::Local);
      benchmark::DoNotOptimize(drift);
    }
    k = (k + 1) % States::kCount;
  }
}
BENCHMARK(BM_FrameJacobians);

/// What the controller computes per cycle: kinematics, M, h, 6 frame Jacobians and drifts,
/// CoM + Jacobian + drift, Ag and dAg*v.
void BM_CycleDynamics(benchmark::State& st) {
  const Model& m = talos();
  Data d(m);
  const States& s = states();
  std::vector<int> frames;
  for (const char* f : kControllerFrames) frames.push_back(m.requireFrame(f));
  Matrix6X J(6, m.nv);
  int k = 0;
  for (auto _ : st) {
    computeCycleTerms(m, d, s.q[k], s.v[k]);
    for (int f : frames) {
      frameJacobian(m, d, f, ReferenceFrame::Local, J);
      benchmark::DoNotOptimize(J.data());
      Motion drift = frameDrift(m, d, f, ReferenceFrame::Local);
      benchmark::DoNotOptimize(drift);
    }
    benchmark::DoNotOptimize(d.M.data());
    benchmark::DoNotOptimize(d.Ag.data());
    k = (k + 1) % States::kCount;
  }
}
BENCHMARK(BM_CycleDynamics);

}  // namespace

BENCHMARK_MAIN();
