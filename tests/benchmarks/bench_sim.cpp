// Benchmark of the Bullet plant: one 1 ms step of TALOS standing on both feet (BM_SimStep).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/plant_config.hpp"

namespace {

using passid::sim_bridge::Plant;

// Standing: half-sitting on the ground, holding torques = a stiff joint PD about half-sitting
// (computed once per step from the plant's state, cheap next to the step). The robot has
// settled for 0.5 s before timing starts, so both feet carry it with full contact manifolds.
void BM_SimStep(benchmark::State& state) {
  const auto path = std::filesystem::path(PASSID_CONFIG_DIR) / "sim" / "talos_plant.yaml";
  Plant plant(passid::sim_bridge::loadPlantConfig(path.string()));
  const auto& model = plant.model();
  const Eigen::VectorXd q_ref = plant.halfSitting().tail(model.nj);
  const Eigen::VectorXd kp = 50.0 * model.effort_limit;
  const Eigen::VectorXd kd = 0.5 * model.effort_limit;
  Eigen::VectorXd tau(model.nj);
  const auto control = [&] {
    tau = kp.cwiseProduct(q_ref - plant.q().tail(model.nj)) -
          kd.cwiseProduct(plant.v().tail(model.nj));
  };
  for (int k = 0; k < 500; ++k) {
    control();
    plant.step(tau);
  }
  for (auto _ : state) {
    control();
    plant.step(tau);
    benchmark::DoNotOptimize(plant.q().data());
  }
  state.counters["fallen"] = plant.fallen() ? 1.0 : 0.0;
  state.counters["base_z"] = plant.q()[2];
}
BENCHMARK(BM_SimStep)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
