// The analysis of a force-contact run (plateau force RMS, contact-loss delay, tank, passivity,
// step times) from its per-cycle samples: shared by the in-process runner and `passid run`.
#pragma once

#include <string>

#include "passid/planner_bridge/run_inprocess.hpp"
#include "passid/planner_bridge/scenario.hpp"
#include "passid/planner_bridge/scripted_timeline.hpp"

namespace passid::planner_bridge {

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
/// the removal, tank min/max, passivity violations (cycles with status Ok and
/// h_dot - port_power > monitor.tolerance), fallbacks, bad states, step-time median and p99, and
/// a fall when `events` says so or the base height went below monitor.fall_height. mode comes
/// from the scenario; wall_time_s is left 0.
RunSummary summarise(const Scenario& scenario, const ScriptInfo& script, const RunSamples& samples,
                     const RunEvents& events = {});

/// The p-quantile (0..1, nearest rank) of x; 0 when empty.
double quantile(std::vector<double> x, double p);

}  // namespace passid::planner_bridge
