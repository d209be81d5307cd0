// The plant configuration of a scenario: its sim.config with its sim.bodies added to the world.
#pragma once

#include "passid/scenario/scenario.hpp"
#include "passid/sim_bridge/plant_config.hpp"

namespace passid::sim_bridge {

/// loadPlantConfig(scenario's sim.config) with sim.bodies added to its world, validated; the
/// robot of the plant configuration must be the scenario's (scenario::ScenarioError otherwise).
PlantConfig scenarioPlantConfig(const scenario::Scenario& scenario);

}  // namespace passid::sim_bridge
