// Google Benchmark of the walk: planning the 20 cm step walk, and one control cycle while walking.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "passid/dynamics/urdf_loader.hpp"
#include "passid/inprocess/run_inprocess.hpp"
#include "passid/planning/walk_posture.hpp"
#include "passid/planning/walk_timeline.hpp"
#include "passid/run_analysis/run_analysis.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"
#include "recorded_qp_bench.hpp"

namespace {

using namespace passid;

const std::string kWalk = std::string(PASSID_CONFIG_DIR) + "/scenarios/walk_20cm.yaml";

/// walk_20cm's scenario, the robot model and its initial configuration on the plant.
struct Walk20 {
  scenario::Scenario s = scenario::loadScenario(kWalk);
  sim_bridge::Plant plant{sim_bridge::scenarioPlantConfig(s)};
  dynamics::Model model = dynamics::buildModelFromUrdfFile(plant.config().urdf);
  Eigen::VectorXd q0 = plant.q();
  planning::WalkSettings w = planning::parseWalkSettings(s);
};

/// BM_WalkPlan: footsteps, the ZMP preview CoM (Riccati gains included) and the timeline of
/// walk_20cm (11 steps, 21 s), as the planner and the controller build it at start.
void BM_WalkPlan(benchmark::State& st) {
  const Walk20 k;
  for (auto _ : st) {
    wbc::ReferenceTimeline timeline;
    const planning::WalkPlan plan =
        planning::planScenarioWalk(k.s, k.w, k.model, k.q0, planning::flatGround());
    planning::appendWalkTimeline(k.w, plan, timeline);
    benchmark::DoNotOptimize(timeline.segments().data());
  }
}
BENCHMARK(BM_WalkPlan)->Unit(benchmark::kMillisecond);

/// BM_WalkPosture: the posture reference that follows walk_20cm (planner.walk.posture: plan):
/// whole-body IK at every com_segment knot and its two neighbours, the posture pieces.
void BM_WalkPosture(benchmark::State& st) {
  const Walk20 k;
  const planning::WalkPlan plan =
      planning::planScenarioWalk(k.s, k.w, k.model, k.q0, planning::flatGround());
  const planning::SoleFrames frames = planning::soleFrames(k.s, k.w, k.model);
  wbc::ReferenceTimeline walk;
  planning::appendWalkTimeline(k.w, plan, walk);
  for (auto _ : st) {
    wbc::ReferenceTimeline timeline = walk;
    planning::appendWalkPosture(k.w, plan, k.model, k.q0, frames, "posture", timeline);
    benchmark::DoNotOptimize(timeline.segments().data());
  }
}
BENCHMARK(BM_WalkPosture)->Unit(benchmark::kMillisecond);

/// BM_WalkControllerStep: one control cycle (plan applied, controller step: state in -> torque out)
/// while walk_20cm walks on the Bullet plant (the plant's step is not counted); 2.5 s of walking
/// from the first lift-off (single and double supports, swings, contacts added and released).
void BM_WalkControllerStep(benchmark::State& st) {
  const scenario::Scenario s = scenario::loadScenario(kWalk);
  std::vector<double> samples;
  samples.reserve(1 << 16);
  for (auto _ : st) {
    st.PauseTiming();
    sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
    inprocess::Prepared built = inprocess::prepare(s, plant);
    control::ControlCycle& cycle = *built.cycle;
    control::PlantState& state = cycle.state();
    for (int k = 0; k < 4500; ++k) {
      const double t = plant.time();
      state.t = t;
      inprocess::readPlantState(plant, state);
      const auto a = std::chrono::steady_clock::now();
      const wbc::ControllerOutput& out = cycle.update(state);
      const auto b = std::chrono::steady_clock::now();
      if (t >= 2.0) samples.push_back(std::chrono::duration<double, std::micro>(b - a).count());
      if (out.status != wbc::StepStatus::Ok) {
        st.SkipWithError("controller fell back");
        break;
      }
      plant.step(out.tau);
    }
    st.ResumeTiming();
  }
  st.counters["median_us"] = run_analysis::quantile(samples, 0.5);
  st.counters["p99_us"] = run_analysis::quantile(samples, 0.99);
  st.counters["cycles"] = static_cast<double>(samples.size());
}
BENCHMARK(BM_WalkControllerStep)->Unit(benchmark::kMillisecond)->Iterations(1);

/// 1,000 consecutive QPs of the controller while walk_20cm walks on the Bullet plant, from the
/// first lift-off (t = 2.0 s: the release, the swing, single support), recorded once.
const std::vector<qp::Problem>& recordedWalkQps() {
  static const std::vector<qp::Problem> qps = [] {
    const scenario::Scenario s = scenario::loadScenario(kWalk);
    sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
    inprocess::Prepared built = inprocess::prepare(s, plant);
    control::ControlCycle& cycle = *built.cycle;
    control::PlantState& state = cycle.state();
    std::vector<qp::Problem> out;
    for (int k = 0; k < 3000; ++k) {
      state.t = plant.time();
      inprocess::readPlantState(plant, state);
      const wbc::ControllerOutput& o = cycle.update(state);
      if (k >= 2000) out.push_back(cycle.controller().lastProblem());
      plant.step(o.tau);
    }
    return out;
  }();
  return qps;
}

/// BM_QpRecordedWalk: the solver on the walk's recorded QPs (BM_QpRecorded's are the force
/// scenario's), cold (0) or warm-started from the previous tick (1).
void BM_QpRecordedWalk(benchmark::State& st) {
  bench::solveRecordedQps(st, recordedWalkQps());
}
BENCHMARK(BM_QpRecordedWalk)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
