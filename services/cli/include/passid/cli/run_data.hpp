// What the recorder keeps of a run for its summary (beside the CSV files it writes).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace passid::cli {

struct Point3 {
  double x, y, z;
};
struct StateRow {
  std::uint64_t seq;
  double t, base_z;
  int flags;
  Point3 base;
  /// position, quaternion xyzw (the plant's ground truth); base-frame linear, angular velocity
  Eigen::Matrix<double, 7, 1> base_q = Eigen::Matrix<double, 7, 1>::Zero();
  Eigen::Matrix<double, 6, 1> base_v = Eigen::Matrix<double, 6, 1>::Zero();
};
struct TankRow {
  std::uint64_t seq;
  double t, energy, alpha, beta, gamma, port_power, h, h_dot, s, s_paper, lambda_kp_min_eig;
  int mode;
};
struct StatusRow {
  std::uint64_t seq;
  double t, total_us, force_desired, force_measured, com_x, com_y, com_z, contact_residual,
      plan_time;
  int step_status;
  bool contact_lost;
  Point3 com_reference, left_sole, right_sole, left_sole_reference, right_sole_reference;
  bool base_estimated = false;  ///< the controller estimated its base
  Eigen::Matrix<double, 7, 1> base_q = Eigen::Matrix<double, 7, 1>::Zero();  ///< as StateRow's
  Eigen::Matrix<double, 6, 1> base_v = Eigen::Matrix<double, 6, 1>::Zero();
};
struct EventRow {
  double t;
  std::string source, kind, text;
  double value;
};
struct ReportRow {
  double t, independent_margin;
  std::uint64_t independent_violations, independent_checked, consistency_violations,
      tank_violations, samples;
};

/// Per topic: samples received; dropped by the recorder's queue; lost (written by their writer,
/// never received: gaps in the writer's DDS sequence numbers); gaps in the samples' own seq
/// (lost, or never sent: a controller that skipped a state); repeats (a seq not above the last
/// one: a sample the lockstep sim sent again, or a stale one); invalid (a non-finite field) and
/// implausible (a seq far ahead) samples, kept out of `file` and written to `rejected_file`.
struct TopicStats {
  std::string topic, file, rejected_file;
  std::uint64_t received = 0, dropped = 0, lost = 0, seq_gaps = 0, written = 0, repeated = 0,
                invalid = 0, implausible = 0;
};

struct RecordedRun {
  std::vector<StateRow> states;
  std::vector<std::uint64_t> command_seqs;
  std::vector<TankRow> tanks;
  std::vector<StatusRow> statuses;
  std::vector<EventRow> events;
  std::optional<ReportRow> last_report;
  std::vector<TopicStats> topics;
  /// The last recorded command seq of each controller whose batch stream ended without its
  /// `last` batch (killed): the cycles after it, up to a batch, may have gone with it.
  std::vector<std::uint64_t> unfinished_command_ends;
  double real_time_factor = 0.0;  ///< sim time / wall time between the first and last state
  double wall_time_s = 0.0;       ///< since the first state
  std::string write_error;        ///< the first failed write to a topic file ("" if none)
};

}  // namespace passid::cli
