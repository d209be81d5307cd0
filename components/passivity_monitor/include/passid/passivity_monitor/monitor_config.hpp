// The monitor's settings: the `monitor:` section of a scenario YAML, with --set overrides.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "passid/passivity_monitor/consistency_check.hpp"

namespace passid::passivity_monitor {

/// A bad file, key or value; the message names the file, the field and the value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Ranges shared by the YAML check and the runtime parameters.
inline constexpr double kMaxRateTolerance = 1e3;         // W
inline constexpr double kMaxIndependentTolerance = 1e3;  // J
inline constexpr double kMaxTankTolerance = 1.0;         // J

struct MonitorConfig {
  Tolerances
      tolerances;  ///< monitor.tolerance, monitor.independent_tolerance, monitor.tank_tolerance
  int match_window = 256;  ///< monitor.match_window: cycles the seq ring holds [2, 65536]
};

/// Reads `file`, applies the `monitor.*` entries of `sets` ("key.path=value", value parsed as
/// YAML; other keys are ignored: they belong to other components), then reads `monitor:`.
/// A missing section or key keeps the default. Other keys of the section are ignored.
MonitorConfig loadMonitorConfig(const std::string& file, const std::vector<std::string>& sets);

}  // namespace passid::passivity_monitor
