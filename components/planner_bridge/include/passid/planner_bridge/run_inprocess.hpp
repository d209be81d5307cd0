// Runs a force-contact scenario in one process: Bullet plant + wbc controller + supervisor,
// recording every cycle into preallocated vectors, and summarises the run.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "passid/planner_bridge/scenario.hpp"
#include "passid/sim_bridge/plant_config.hpp"
#include "passid/wbc/controller.hpp"

namespace passid::sim_bridge {
class Plant;
}

namespace passid::planner_bridge {

/// One entry per control cycle (all vectors have the same length).
struct RunSamples {
  /// force_measured: the raw normal force at the tool tip; force_filtered: what the force
  /// task and the detector saw.
  /// s: the task potential S (TankState.s); lambda_kp: the last min eig sym(Lambda Kp).
  std::vector<double> t, force_desired, force_measured, force_filtered, e_tank, alpha, beta, gamma,
      base_height, port_power, h, h_dot, step_time_us, s, lambda_kp;
  std::vector<Eigen::Vector3d> com, tool_position;  ///< CoM and tool frame origin (world)
  /// Walk: base position, the CoM reference and the soles with their references (world).
  std::vector<Eigen::Vector3d> base_position, com_reference, left_foot, right_foot, left_foot_ref,
      right_foot_ref;
  std::vector<int> status;  ///< wbc::StepStatus as int
  void reserve(std::size_t n);
  std::size_t size() const { return t.size(); }
};

struct RunSummary {
  std::string mode;
  int cycles = 0;
  bool fell = false;
  double fall_time = -1.0;
  std::string fall_reason;
  double force_rms_10n = -1.0, force_rms_30n = -1.0;  ///< [N] on the plateaus, after the settle
  double contact_loss_time = -1.0;                    ///< [s] detector fired (-1: never)
  double contact_loss_detect_delay = -1.0;            ///< [s] after the block's removal
  std::string contact_loss_reason;
  double tank_min = 0.0, tank_max = 0.0;  ///< [J]
  /// The consistency check of the controller's own figures: cycles with status Ok and
  /// Hdot > -v^T N^T tau + tolerance, and the worst excess [W].
  int consistency_violations = 0;
  double worst_rate_excess = 0.0;
  double storage_min = 0.0;        ///< [J] smallest task potential S (>= 0 by construction)
  double lambda_kp_min_eig = 0.0;  ///< smallest min eig sym(Lambda Kp) of the run's checks
  /// The independent check (passivity_monitor::IndependentCheck) over the plant's states:
  /// states checked, violations, smallest margin [J], delivered energy [J], unchecked time [s].
  long long independent_checked = -1, independent_violations = -1;
  double independent_margin_min = 0.0, independent_work = 0.0, unchecked_time = 0.0;
  double independent_first_violation = -1.0;  ///< [s] sim time of the first violation (-1: none)
  /// The balance of the delivered energy against the declared storage's decrease.
  long long balance_violations = -1;
  double balance_max = 0.0;        ///< [J] largest W(t_m) - (G(0) - G_m)
  double storage_floor_min = 0.0;  ///< [J] smallest declared storage G_m - E_min
  int fallbacks = 0, bad_states = 0;
  double step_time_median_us = 0.0, step_time_p99_us = 0.0;
  double min_base_height = 0.0;
  double wall_time_s = 0.0;
  // walk scenarios (planner.walk); -1 when not a walk
  bool walk = false;
  double distance_x = -1.0;      ///< [m] base forward travel (x) from the first to the last sample
  double com_rms = -1.0;         ///< [m] RMS of |CoM - reference|
  double feet_rms = -1.0;        ///< [m] RMS of |sole - reference| over both soles
  double beta_zero_time = -1.0;  ///< [s] time with beta below 1e-3
  int steps_planned = 0;
};

struct RunResult {
  RunSummary summary;
  RunSamples samples;
};

/// What the controller reads of the plant: the joint positions and velocities from its sensors,
/// the base pose and twist from its ground truth (no base estimator). q, v sized nq, nv.
void readControllerState(const sim_bridge::Plant& plant, Eigen::VectorXd& q, Eigen::VectorXd& v);

/// The plant configuration of a scenario: sim.config with sim.bodies added to its world.
sim_bridge::PlantConfig scenarioPlantConfig(const Scenario& scenario);

/// Runs the scenario to its duration (or until 0.5 s after a fall). The controller reads the
/// plant's sensors: joint positions/velocities and the left wrist F/T from sensors(), the base
/// pose and twist from the plant's ground truth (no base estimator). `fault` is test-only (the
/// mutation tests of the passivity checks).
RunResult runInProcess(const Scenario& scenario, const wbc::FaultInjection& fault = {});

/// Writes the samples as CSV (one header line, one row per cycle).
void writeCsv(const std::string& path, const RunSamples& samples);

/// Human-readable summary, one line per figure.
std::string describe(const RunSummary& summary);

}  // namespace passid::planner_bridge
