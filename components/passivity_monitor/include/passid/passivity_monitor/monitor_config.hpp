// The monitor's settings: the `monitor:` section of a scenario YAML, with --set overrides.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "passid/config/error.hpp"
#include "passid/config/monitor_section.hpp"
#include "passid/passivity_monitor/consistency_check.hpp"

namespace passid::passivity_monitor {

/// A bad file, key or value (config::ConfigError); the message names the file, the field and
/// the value.
using config::ConfigError;

/// Ranges shared by the file's check and the runtime parameters (config/monitor_section.hpp).
using config::kMaxIndependentTolerance;
using config::kMaxRateTolerance;
using config::kMaxTankTolerance;

struct MonitorConfig {
  Tolerances
      tolerances;  ///< monitor.tolerance, monitor.independent_tolerance, monitor.tank_tolerance
  int match_window = 256;  ///< monitor.match_window: cycles the seq ring holds [2, 65536]
};

/// Reads `file`, applies the `monitor.*` entries of `sets` (config::applySets scoped to
/// `monitor`, missing maps created; other keys belong to other components), then reads
/// `monitor:` (config::readMonitorSection: a missing section or key keeps the default).
MonitorConfig loadMonitorConfig(const std::string& file, const std::vector<std::string>& sets);

}  // namespace passid::passivity_monitor
