// passid-sim: the Bullet plant of TALOS as a DDS service (see sim_bridge/README.md).
#include <CLI/CLI.hpp>

#include <iostream>
#include "passid/dds/command_line.hpp"

#include "passid/sim_bridge/sim_component.hpp"

int main(int argc, char** argv) {
  CLI::App app{"passid-sim: the Bullet plant of TALOS over DDS"};
  passid::sim_bridge::SimOptions options;
  passid::sim_bridge::addSimOptions(app, options);
  CLI11_PARSE(app, argc, argv);
  if (!passid::dds::applyComponentScheduling(options.common, "passid-sim")) return 2;
  passid::sim_bridge::SimComponent sim(options);
  return sim.run();
}
