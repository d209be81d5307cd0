// readMonitorSection: one set of rules for the monitor section.
#include "passid/config/monitor_section.hpp"

#include <cmath>

namespace passid::config {

MonitorSection readMonitorSection(const Node& root) {
  MonitorSection m;
  const Node n = root["monitor"];
  if (n.isNull()) return m;
  if (!n.isMap()) n.fail("'" + n.dump() + "' is not a map");
  n.onlyKeys({"tolerance", "independent_tolerance", "tank_tolerance", "match_window", "fall_height",
              "force_settle"});
  m.tolerance = n["tolerance"].inRange(0.0, kMaxRateTolerance, m.tolerance);
  m.independent_tolerance =
      n["independent_tolerance"].inRange(0.0, kMaxIndependentTolerance, m.independent_tolerance);
  m.tank_tolerance = n["tank_tolerance"].inRange(0.0, kMaxTankTolerance, m.tank_tolerance);
  const Node w = n["match_window"];
  // at least three 10-cycle batches: the sim's states lead the controller's cycles by a batch
  const double window = w.inRange(32, 65536, m.match_window);
  if (window != std::floor(window)) w.fail(w.dump() + " is not an integer");
  m.match_window = static_cast<int>(window);
  m.fall_height = n["fall_height"].inRange(0.0, 10.0, m.fall_height);
  m.force_settle = n["force_settle"].inRange(0.0, 1e3, m.force_settle);
  return m;
}

}  // namespace passid::config
