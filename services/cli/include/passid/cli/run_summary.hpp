// The summary of one `passid run`: recorded data -> run_analysis::summarise -> summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "passid/cli/run_data.hpp"
#include "passid/planning/scripted_timeline.hpp"
#include "passid/run_analysis/run_analysis.hpp"
#include "passid/scenario/scenario.hpp"

namespace passid::cli {

/// The script of the scenario (force plateaus, target body) from its planner section, on the
/// robot model named by the scenario, from the robot's half-sitting.
planning::ScriptInfo scenarioScript(const scenario::Scenario& scenario);

/// One entry per controller_status sample, joined by seq with robot_state and tank_state
/// (NaN where the partner is missing). base_height is the base z minus the scenario's ground.
run_analysis::RunSamples toRunSamples(const scenario::Scenario& scenario, const RecordedRun& run);
/// The same with the ground height already known (the plant file is read once).
run_analysis::RunSamples toRunSamples(const RecordedRun& run, double ground_height);

/// Every robot_state seq (the last one excepted: its command may still be in flight when the
/// run stops) against the joint_command seqs: states without a command, and extra commands.
struct CommandCheck {
  /// For each recorded state but the last (whose command may still be on its way): its command
  /// was recorded; or it was lost by the recorder (the controller wrote it: a gap in its
  /// writer's DDS sequence numbers, joint_command's `lost`, accounts for it); or it was not
  /// sent (the controller skipped the state: stopped, killed, or before it started).
  /// duplicate: commands seen again for a state (the controller re-sends the same command when
  /// the lockstep sim re-sends a state whose command was lost on the best-effort 1 kHz topics;
  /// it never computes a state twice). in_unsent_batch: states without a recorded command
  /// within a batch (topics::kTelemetryBatch - 1 cycles) after the last command of a controller
  /// killed mid-run: sent to the sim or not, their commands were in the batch it never sent, so
  /// neither not_sent nor lost is known. ok means no state went without a command.
  std::uint64_t states = 0, not_sent = 0, duplicate = 0, lost_by_recorder = 0, in_unsent_batch = 0;
};
CommandCheck checkCommandsPerState(const RecordedRun& run);

/// summary.json: fell, fall_time (null when standing), force_rms_10n/30n, contact-loss delay,
/// tank_min/max, passivity_violations (the monitor's, from monitor_json or the last
/// PassivityReport; -1 when neither came), step times, real_time_factor, mode, samples,
/// dropped_samples, commands_per_state, duration, topics, end reason.
nlohmann::json summaryJson(const scenario::Scenario& scenario, const RecordedRun& run,
                           const std::string& monitor_json, const std::string& end_reason);

/// A few lines for the terminal.
std::string describeSummary(const nlohmann::json& summary);

/// summary.json of --compare: both summaries and the differences that matter.
nlohmann::json compareJson(const nlohmann::json& passive, const nlohmann::json& classic);
std::string describeComparison(const nlohmann::json& comparison);

}  // namespace passid::cli
