// loadMonitorConfig: the scenario file, its monitor.* overrides and the monitor section.
#include "passid/passivity_monitor/monitor_config.hpp"

#include "passid/config/node.hpp"

namespace passid::passivity_monitor {

MonitorConfig loadMonitorConfig(const std::string& file, const std::vector<std::string>& sets) {
  config::Node root = config::Node::loadFile(file);
  if (!root.isMap()) throw ConfigError(file + ": the top level is not a map");
  config::applySets(root, sets, config::SetRules{"monitor", true, ""});
  const config::MonitorSection m = config::readMonitorSection(root);
  MonitorConfig c;
  c.tolerances.rate = m.tolerance;
  c.tolerances.independent = m.independent_tolerance;
  c.tolerances.tank = m.tank_tolerance;
  c.match_window = m.match_window;
  return c;
}

}  // namespace passid::passivity_monitor
