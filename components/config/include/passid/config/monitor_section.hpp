// The monitor: section of a scenario, read by the passivity monitor and by the run analysis alike
// (neither depends on the other).
#pragma once

#include "passid/config/node.hpp"

namespace passid::config {

/// Ranges shared by the file's check and the monitor's runtime parameters.
inline constexpr double kMaxRateTolerance = 1e3;         // W
inline constexpr double kMaxIndependentTolerance = 1e3;  // J
inline constexpr double kMaxTankTolerance = 1.0;         // J

/// monitor.*: every key optional (these defaults), each within its range.
struct MonitorSection {
  double tolerance = 1e-6;  ///< [W] slack of the consistency check Hdot <= -v^T N^T tau, [0, 1e3]
  /// [J] slack of the independent check W(t) <= H(0) - E_min and of the balance, [0, 1e3]
  double independent_tolerance = 1e-3;
  double tank_tolerance = 1e-9;  ///< [J] slack of the tank bounds, [0, 1]
  int match_window = 256;        ///< cycles the monitor's seq ring holds, [2, 65536]
  double fall_height = 0.8;      ///< [m] the base below this counts as a fall, [0, 10]
  double force_settle = 2.0;     ///< [s] skipped at the start of a force plateau, [0, 1e3]
};

/// Reads root["monitor"] (absent or null: the defaults; not a map: ConfigError).
MonitorSection readMonitorSection(const Node& root);

}  // namespace passid::config
