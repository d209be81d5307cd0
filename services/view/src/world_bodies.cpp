// The scenario read as the sim reads it (scenarioPlantConfig), so the page draws the boxes the
// plant simulates; a box with mass (free) is drawn at its initial pose.
#include "passid/view/world_bodies.hpp"

#include <utility>

#include "passid/scenario/scenario.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"

namespace passid::view {

WorldBodies WorldBodies::fromScenario(const std::string& scenario_file) {
  WorldBodies w;
  w.boxes_ = sim_bridge::scenarioPlantConfig(scenario::loadScenario(scenario_file)).boxes;
  return w;
}

std::vector<bool> WorldBodies::presentAt(double t) const {
  std::vector<bool> present;
  for (const auto& b : boxes_) present.push_back(b.add_at <= t && t < b.remove_at);
  return present;
}

bool WorldBodies::at(double t) {
  std::vector<bool> now = presentAt(t);
  const bool changed = !started_ || now != present_;
  started_ = true;
  present_ = std::move(now);
  return changed;
}

nlohmann::json WorldBodies::json(const std::vector<bool>& present) const {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < boxes_.size() && i < present.size(); ++i) {
    if (!present[i]) continue;
    const auto& b = boxes_[i];
    out.push_back({{"name", b.name},
                   {"kind", "box"},
                   {"size", {b.size.x(), b.size.y(), b.size.z()}},
                   {"p", {b.position.x(), b.position.y(), b.position.z()}},
                   {"q",
                    {b.quaternion_xyzw[0], b.quaternion_xyzw[1], b.quaternion_xyzw[2],
                     b.quaternion_xyzw[3]}}});
  }
  return out;
}

}  // namespace passid::view
