// Benchmarks of passid view's per-message work on its server thread: one pose of TALOS (forward
// kinematics of 54 shaped links + JSON, BM_ViewPose, 30 a second by default) and one series row
// (BM_ViewSeriesRow, 50 a second).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "passid/view/robot_scene.hpp"
#include "passid/view/view_messages.hpp"

namespace {

std::string talosUrdf() {
  std::ifstream in(std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void BM_ViewPose(benchmark::State& state) {
  passid::view::RobotScene scene(talosUrdf(), {"left_ankle", "right_ankle"},
                                 {"left_sole_link", "right_sole_link"}, "talos.urdf");
  passid::msg::RobotState s;
  s.nj(static_cast<unsigned short>(scene.jointCount()));
  for (int i = 0; i < scene.jointCount(); ++i) s.q()[i] = 0.01 * i;
  s.base_position().z(1.02);
  s.base_orientation().w(1.0);
  s.imu_orientation().w(1.0);
  s.n_wrenches(2);
  s.wrench()[0].force().z(400.0);
  s.wrench()[1].force().z(400.0);
  nlohmann::json pose;
  std::string why;
  std::size_t bytes = 0;
  for (auto _ : state) {
    s.t(s.t() + 0.001);
    scene.poseMessage(s, Eigen::Vector3d(0.3, 0.5, 0.5), Eigen::Vector3d(0, 0, 0.87), pose, why);
    const std::string text = pose.dump();
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_ViewPose)->Unit(benchmark::kMicrosecond);

void BM_ViewSeriesRow(benchmark::State& state) {
  std::vector<passid::view::SeriesRow> rows(1);
  auto& r = rows[0];
  r = {12.345, 12345, 2.3456789, 0.1, 5.0, 0.0, 1.0, 1.0, 10.0, 9.87654321, 2.25, 0.8774, 1.0205};
  for (auto _ : state) {
    r.t += 0.02;
    const std::string text = passid::view::seriesMessage(rows).dump();
    benchmark::DoNotOptimize(text.data());
  }
}
BENCHMARK(BM_ViewSeriesRow)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
