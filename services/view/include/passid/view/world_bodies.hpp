// The static boxes a scenario adds to the plant's world (sim.bodies, e.g. the force scenario's
// block), as the page draws them: those present at a sim time (add_at <= t < remove_at).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "passid/sim_bridge/plant_config.hpp"

namespace passid::view {

class WorldBodies {
 public:
  WorldBodies() = default;
  /// The scenario's sim.bodies; raises the scenario's errors (naming the file and the field).
  static WorldBodies fromScenario(const std::string& scenario_file);

  bool empty() const { return boxes_.empty(); }
  /// Which boxes are in the world at sim time t (one flag per box).
  std::vector<bool> presentAt(double t) const;
  /// The "bodies" of a model message: the boxes flagged present.
  nlohmann::json json(const std::vector<bool>& present) const;

 private:
  std::vector<sim_bridge::BoxConfig> boxes_;
};

}  // namespace passid::view
