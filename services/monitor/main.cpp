// passid-monitor: the independent passivity check of a running controller, over DDS.
#include <CLI/CLI.hpp>

#include "passid/dds/command_line.hpp"

#include "passid/passivity_monitor/monitor_component.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "passid-monitor: checks the storage balance and the tank bounds of the "
      "controller from robot_state, joint_command and tank_state "
      "(components/passivity_monitor/README.md)"};
  passid::passivity_monitor::MonitorOptions options;
  passid::passivity_monitor::addMonitorOptions(app, options);
  CLI11_PARSE(app, argc, argv);
  if (!passid::dds::applyComponentScheduling(options.common, "passid-monitor")) return 2;
  passid::passivity_monitor::MonitorComponent monitor(options);
  return monitor.run();
}
