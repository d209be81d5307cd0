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

/// Runs `body(model, data, q, v, a)` once per iteration, cycling through the state pool.
template <typename Body>
void overStates(benchmark::State& st, Body body) {
  const Model& m = talos();
  Data d(m);
  const States& s = states();
  int k = 0;
  for (auto _ : st) {
    body(m, d, s.q[k], s.v[k], s.a[k]);
    k = (k + 1) % States::kCount;
  }
}

using Vec = Eigen::VectorXd;

void BM_Rnea(benchmark::State& st) {
  overStates(st, [](const Model& m, Data& d, const Vec& q, const Vec& v, const Vec& a) {
    benchmark::DoNotOptimize(rnea(m, d, q, v, a).data());
  });
}
BENCHMARK(BM_Rnea);

void BM_NonLinearEffects(benchmark::State& st) {
  overStates(st, [](const Model& m, Data& d, const Vec& q, const Vec& v, const Vec&) {
    benchmark::DoNotOptimize(nonLinearEffects(m, d, q, v).data());
  });
}
BENCHMARK(BM_NonLinearEffects);

void BM_Crba(benchmark::State& st) {
  overStates(st, [](const Model& m, Data& d, const Vec& q, const Vec&, const Vec&) {
    benchmark::DoNotOptimize(crba(m, d, q).data());
  });
}
BENCHMARK(BM_Crba);

void BM_ForwardDynamics(benchmark::State& st) {
  overStates(st, [](const Model& m, Data& d, const Vec& q, const Vec& v, const Vec& a) {
    benchmark::DoNotOptimize(forwardDynamics(m, d, q, v, a).data());
  });
}
BENCHMARK(BM_ForwardDynamics);

/// Frame Jacobians (LOCAL) and drifts of the six controller frames, as the controller reads them.
void frameTerms(const Model& m, const Data& d, const std::vector<int>& frames, Matrix6X& J) {
  for (int f : frames) {
    frameJacobian(m, d, f, ReferenceFrame::Local, J);
    benchmark::DoNotOptimize(J.data());
    Motion drift = frameDrift(m, d, f, ReferenceFrame::Local);
    benchmark::DoNotOptimize(drift);
  }
}

std::vector<int> controllerFrames() {
  std::vector<int> frames;
  for (const char* f : kControllerFrames) frames.push_back(talos().requireFrame(f));
  return frames;
}

/// Six frame Jacobians (LOCAL) and their drifts, after forward kinematics and joint Jacobians.
void BM_FrameJacobians(benchmark::State& st) {
  const std::vector<int> frames = controllerFrames();
  Matrix6X J(6, talos().nv);
  overStates(st, [&](const Model& m, Data& d, const Vec& q, const Vec& v, const Vec&) {
    forwardKinematics(m, d, q, v);
    computeJointJacobians(m, d);
    frameTerms(m, d, frames, J);
  });
}
BENCHMARK(BM_FrameJacobians);

/// What the controller computes per cycle: kinematics, M, h, 6 frame Jacobians and drifts,
/// CoM + Jacobian + drift, Ag and dAg*v.
void BM_CycleDynamics(benchmark::State& st) {
  const std::vector<int> frames = controllerFrames();
  Matrix6X J(6, talos().nv);
  overStates(st, [&](const Model& m, Data& d, const Vec& q, const Vec& v, const Vec&) {
    computeCycleTerms(m, d, q, v);
    frameTerms(m, d, frames, J);
    benchmark::DoNotOptimize(d.M.data());
    benchmark::DoNotOptimize(d.Ag.data());
  });
}
BENCHMARK(BM_CycleDynamics);

}  // namespace

BENCHMARK_MAIN();
