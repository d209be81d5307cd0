// scenarioPlantConfig: sim.config + sim.bodies of a scenario.
#include "passid/sim_bridge/scenario_plant_config.hpp"

#include <filesystem>

namespace passid::sim_bridge {

PlantConfig scenarioPlantConfig(const scenario::Scenario& s) {
  PlantConfig config = loadPlantConfig(s.sim_config, s.sim_overrides);
  if (std::filesystem::weakly_canonical(config.robot_yaml) != s.robot_yaml)
    throw scenario::ScenarioError(s.file + ": robot: '" + s.robot_yaml + "' is not the robot of " +
                                  s.sim_config + " ('" + config.robot_yaml + "')");
  for (const config::Node& body : s.sim_bodies.items()) config.boxes.push_back(readBox(body));
  validate(config);
  return config;
}

}  // namespace passid::sim_bridge
