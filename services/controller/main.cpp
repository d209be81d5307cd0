// passid-controller: the passive whole-body controller as a DDS service (components/controller).
#include <CLI/CLI.hpp>

#include "passid/dds/command_line.hpp"

#include "passid/controller/controller_component.hpp"

int main(int argc, char** argv) {
  CLI::App app{"passid-controller: the passive inverse-dynamics controller over DDS"};
  passid::controller::ControllerOptions options;
  passid::controller::addControllerOptions(app, options);
  CLI11_PARSE(app, argc, argv);
  if (!passid::dds::applyComponentScheduling(options.common, "passid-controller")) return 2;
  passid::controller::ControllerComponent controller(options);
  return controller.run();
}
