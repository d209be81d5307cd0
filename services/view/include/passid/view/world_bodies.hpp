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
  /// Moves to sim time t; true when the boxes present changed (on the first call: always).
  bool at(double t);
  /// The "bodies" of a model message at the time last given to at().
  nlohmann::json json() const { return json(present_); }

 private:
  std::vector<sim_bridge::BoxConfig> boxes_;
  std::vector<bool> present_;  // at the time last given to at()
  bool started_ = false;       // at() was called
};

}  // namespace passid::view
