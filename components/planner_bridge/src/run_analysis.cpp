// summarise(): the run analysis of the force-contact scenario over recorded samples.
#include "passid/planner_bridge/run_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "passid/wbc/controller.hpp"

namespace passid::planner_bridge {

double quantile(std::vector<double> x, double p) {
  if (x.empty()) return 0.0;
  const std::size_t k = std::min(x.size() - 1, static_cast<std::size_t>(p * (x.size() - 1) + 0.5));
  std::nth_element(x.begin(), x.begin() + static_cast<long>(k), x.end());
  return x[k];
}

RunSummary summarise(const Scenario& s, const ScriptInfo& script, const RunSamples& rec,
                     const RunEvents& events) {
  RunSummary sum;
  sum.mode = s.mode;
  sum.cycles = static_cast<int>(rec.size());
  const ScenarioBody& target = s.body(script.target_body);
  const double removal = target.remove_at >= 0.0 ? target.remove_at : s.duration;

  auto rms = [&](double level) {
    double acc = 0.0;
    int count = 0;
    for (const ForcePlateau& p : script.plateaus) {
      if (std::abs(p.force - level) > 1e-9) continue;
      const double a = p.t_start + s.monitor.force_settle, b = std::min(p.t_end, removal);
      for (std::size_t k = 0; k < rec.size(); ++k)
        if (rec.t[k] >= a && rec.t[k] < b) {
          const double e = rec.force_measured[k] - rec.force_desired[k];
          if (!std::isfinite(e)) continue;
          acc += e * e;
          ++count;
        }
    }
    return count ? std::sqrt(acc / count) : -1.0;
  };
  sum.force_rms_10n = rms(10.0);
  sum.force_rms_30n = rms(30.0);

  if (events.contact_loss_time >= 0.0) {
    sum.contact_loss_time = events.contact_loss_time;
    sum.contact_loss_detect_delay = events.contact_loss_time - removal;
    sum.contact_loss_reason = events.contact_loss_reason;
  }

  auto finiteMinMax = [](const std::vector<double>& x, double& lo, double& hi) {
    bool any = false;
    for (double v : x) {
      if (!std::isfinite(v)) continue;
      lo = any ? std::min(lo, v) : v;
      hi = any ? std::max(hi, v) : v;
      any = true;
    }
  };
  finiteMinMax(rec.e_tank, sum.tank_min, sum.tank_max);
  double height_max = 0.0;
  finiteMinMax(rec.base_height, sum.min_base_height, height_max);

  sum.fell = events.fell;
  sum.fall_time = events.fell ? events.fall_time : -1.0;
  sum.fall_reason = events.fall_reason;
  for (std::size_t k = 0; k < rec.size(); ++k) {
    if (rec.base_height[k] < s.monitor.fall_height && (!sum.fell || rec.t[k] < sum.fall_time)) {
      sum.fell = true;
      sum.fall_time = rec.t[k];
      sum.fall_reason = "base height " + std::to_string(rec.base_height[k]) + " m";
      break;
    }
  }

  for (std::size_t k = 0; k < rec.size(); ++k) {
    if (rec.status[k] == static_cast<int>(wbc::StepStatus::Fallback)) ++sum.fallbacks;
    if (rec.status[k] == static_cast<int>(wbc::StepStatus::BadState)) ++sum.bad_states;
    if (rec.status[k] != static_cast<int>(wbc::StepStatus::Ok)) continue;
    const double excess = rec.h_dot[k] - rec.port_power[k];
    if (!std::isfinite(excess)) continue;
    sum.worst_passivity_excess = std::max(sum.worst_passivity_excess, excess);
    if (excess > s.monitor.tolerance) ++sum.passivity_violations;
  }
  std::vector<double> steps;
  steps.reserve(rec.step_time_us.size());
  for (double x : rec.step_time_us)
    if (std::isfinite(x)) steps.push_back(x);
  sum.step_time_median_us = quantile(steps, 0.5);
  sum.step_time_p99_us = quantile(steps, 0.99);
  return sum;
}

}  // namespace passid::planner_bridge
