// The analysis of a run (plateau force RMS, contact-loss delay, tank, passivity,
// step times) from its per-cycle samples: shared by the in-process runner and `passid run`.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "passid/planning/scripted_timeline.hpp"
#include "passid/run_analysis/quantile.hpp"
#include "passid/scenario/scenario.hpp"

namespace passid::run_analysis {

/// One entry per control cycle (all vectors have the same length).
struct RunSamples {
  /// force_measured: the raw normal force at the tool tip; force_filtered: what the force
  /// task and the detector saw.
  /// s: the task potential S (TankState.s), s_paper: eq. 18's S; lambda_kp: the last min eig
  /// sym(Lambda Kp); contact_residual: ControllerOutput::contact_residual (NaN: not recorded).
  std::vector<double> t, force_desired, force_measured, force_filtered, e_tank, alpha, beta, gamma,
      base_height, port_power, h, h_dot, step_time_us, s, s_paper, lambda_kp, contact_residual,
      plan_time;  ///< the plan's time (pacing; NaN: not recorded, the controller's time is used)
  std::vector<Eigen::Vector3d> com, tool_position;  ///< CoM and tool frame origin (world)
  /// Walk: base position, the CoM reference and the soles with their references (world).
  std::vector<Eigen::Vector3d> base_position, com_reference, left_foot, right_foot, left_foot_ref,
      right_foot_ref;
  /// The base estimate against the plant's ground truth (components/estimation): |position
  /// error| [m], orientation error angle [rad], |world linear velocity error| [m/s]; NaN when
  /// the controller read the ground truth.
  std::vector<double> base_position_error, base_orientation_error, base_velocity_error;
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
  double storage_min = 0.0;           ///< [J] smallest task potential S (>= 0 by construction)
  double storage_paper_min = 0.0;     ///< [J] smallest eq. 18 S (negative: Lambda Kp not PSD)
  double contact_residual_max = 0.0;  ///< max of contact_residual over the Ok cycles
  double lambda_kp_min_eig = 0.0;     ///< smallest min eig sym(Lambda Kp) of the run's checks
  /// The independent check (passivity_monitor::IndependentCheck) over the plant's states:
  /// states checked, violations, smallest margin [J], delivered energy [J], unchecked time [s].
  long long independent_checked = -1, independent_violations = -1;
  double independent_margin_min = 0.0, independent_work = 0.0, unchecked_time = 0.0;
  double independent_first_violation = -1.0;  ///< [s] sim time of the first violation (-1: none)
  /// The balance of the delivered energy against the declared storage's decrease.
  long long balance_violations = -1;
  double balance_max = 0.0;        ///< [J] largest W(t_m) - (G(0) - G_m)
  double storage_floor_min = 0.0;  ///< [J] smallest declared storage G_m - E_min
  /// The valves (README.md): turning points of gamma, beta and alpha, each counted after a
  /// swing of at least 0.1 since the previous one of the same coefficient, summed over the
  /// three, per second of the run; the smallest beta.
  double valve_reversals_per_s = 0.0, beta_min = 1.0;
  /// [s] from the end of the draining task (the contact loss's detection; a walk's end) until
  /// beta >= 0.9 and |CoM - reference| <= 1 cm hold to the end of the run (-1: never, or no
  /// such event).
  double recovery_time = -1.0;
  double com_drop_max = 0.0;  ///< [m] largest |CoM height - its reference|
  /// RMS of the base estimate's errors (RunSamples); -1 when the base was not estimated.
  double base_position_error_rms = -1.0, base_orientation_error_rms = -1.0,
         base_velocity_error_rms = -1.0;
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

/// What happened during the run that the samples do not carry (times in s, < 0: never).
struct RunEvents {
  bool fell = false;  ///< the plant reported a fall (the base height is checked as well)
  double fall_time = -1.0;
  std::string fall_reason;
  double contact_loss_time = -1.0;  ///< the controller's detector fired
  std::string contact_loss_reason;
};

/// The summary of a run: force RMS on the plateaus of `script` (skipping the scenario's
/// monitor.force_settle at each start, up to the target body's removal), contact-loss delay after
/// the removal, tank min/max, the consistency check (cycles with status Ok and
/// h_dot - port_power > monitor.tolerance), S min, the smallest min eig sym(Lambda Kp),
/// fallbacks, bad states, step-time median and p99, and
/// a fall when `events` says so or the base height went below monitor.fall_height. mode comes
/// from the scenario; wall_time_s is left 0.
RunSummary summarise(const scenario::Scenario& scenario, const planning::ScriptInfo& script,
                     const RunSamples& samples, const RunEvents& events = {});

/// Turning points of x, each counted once x has moved at least `swing` back from the extreme
/// reached since the previous turning point (hysteresis counting; NaN samples are skipped).
int turningPoints(const std::vector<double>& x, double swing);

/// Appends one sample of the base errors: the estimate (q: position, quaternion xyzw; v:
/// base-frame linear, angular) against the ground truth, or NaN when `estimated` is false.
void addBaseErrors(RunSamples& samples, const Eigen::Matrix<double, 7, 1>& truth_q,
                   const Eigen::Matrix<double, 6, 1>& truth_v,
                   const Eigen::Matrix<double, 7, 1>& estimate_q,
                   const Eigen::Matrix<double, 6, 1>& estimate_v, bool estimated);

/// Writes the samples as CSV (one header line, one row per cycle).
void writeCsv(const std::string& path, const RunSamples& samples);

/// Human-readable summary, one line per figure.
std::string describe(const RunSummary& summary);

}  // namespace passid::run_analysis
