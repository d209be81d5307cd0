// passid-planner: the planner bridge as a DDS service (components/planner_bridge).
#include <CLI/CLI.hpp>

#include "passid/dds/command_line.hpp"

#include "passid/planner_bridge/planner_component.hpp"

int main(int argc, char** argv) {
  CLI::App app{"passid-planner: scenario references over DDS"};
  passid::planner_bridge::PlannerOptions options;
  passid::planner_bridge::addPlannerOptions(app, options);
  CLI11_PARSE(app, argc, argv);
  if (!passid::dds::applyComponentScheduling(options.common, "passid-planner")) return 2;
  passid::planner_bridge::PlannerComponent planner(options);
  return planner.run();
}
