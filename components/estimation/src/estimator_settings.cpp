// EstimatorSettings from the controller file's `estimator` section.
#include "passid/estimation/estimator_settings.hpp"

namespace passid::estimation {

EstimatorSettings EstimatorSettings::fromConfig(const config::Node& n) {
  EstimatorSettings s;
  if (n.isNull()) return s;
  n.onlyKeys({"imu_frame", "feet", "contact_force_on", "contact_force_off", "anchor_settle_time",
              "velocity_crossover", "position_crossover", "gravity", "stream_gap"});
  s.imu_frame = n["imu_frame"].text(s.imu_frame);
  if (n.has("feet")) {
    s.feet.clear();
    for (const config::Node& f : n["feet"].items()) {
      f.onlyKeys({"sensor", "frame"});
      s.feet.push_back({f["sensor"].text(), f["frame"].text()});
    }
    if (s.feet.empty()) n.fail("feet", "no foot");
  }
  s.contact_force_on = n["contact_force_on"].positive(s.contact_force_on);
  s.contact_force_off = n["contact_force_off"].positive(s.contact_force_off);
  if (s.contact_force_off >= s.contact_force_on)
    n.fail("contact_force_off", "value " + std::to_string(s.contact_force_off) +
                                    " must be below contact_force_on (" +
                                    std::to_string(s.contact_force_on) + ")");
  s.anchor_settle_time = n["anchor_settle_time"].positive(s.anchor_settle_time);
  s.velocity_crossover = n["velocity_crossover"].positive(s.velocity_crossover);
  s.position_crossover = n["position_crossover"].positive(s.position_crossover);
  s.stream_gap = n["stream_gap"].positive(s.stream_gap);
  if (n.has("gravity")) {
    const std::vector<double> g = n["gravity"].numbers(3);
    s.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  }
  return s;
}

}  // namespace passid::estimation
