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

namespace {

/// RMS of |a - b| over the samples where both are finite; -1 when there are none.
double rmsDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                   double& acc, int& count) {
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const Eigen::Vector3d e = a[k] - b[k];
    if (!e.allFinite()) continue;
    acc += e.squaredNorm();
    ++count;
  }
  return count ? std::sqrt(acc / count) : -1.0;
}

void summariseWalk(const ScriptInfo& script, const RunSamples& rec, RunSummary& sum) {
  sum.walk = true;
  sum.steps_planned = static_cast<int>(script.walk_plan.steps.size());
  const Eigen::Vector3d* first = nullptr;
  const Eigen::Vector3d* last = nullptr;
  for (const Eigen::Vector3d& p : rec.base_position)
    if (p.allFinite()) {
      if (!first) first = &p;
      last = &p;
    }
  sum.distance_x = first ? last->x() - first->x() : -1.0;
  double acc = 0.0;
  int count = 0;
  sum.com_rms = rmsDistance(rec.com, rec.com_reference, acc, count);
  acc = 0.0;
  count = 0;
  rmsDistance(rec.left_foot, rec.left_foot_ref, acc, count);
  sum.feet_rms = rmsDistance(rec.right_foot, rec.right_foot_ref, acc, count);
  double zero = 0.0;
  for (std::size_t k = 1; k < rec.size(); ++k)
    if (std::isfinite(rec.beta[k]) && rec.beta[k] < 1e-3) zero += rec.t[k] - rec.t[k - 1];
  sum.beta_zero_time = zero;
}

}  // namespace

RunSummary summarise(const Scenario& s, const ScriptInfo& script, const RunSamples& rec,
                     const RunEvents& events) {
  RunSummary sum;
  sum.mode = s.mode;
  sum.cycles = static_cast<int>(rec.size());
  double removal = s.duration;
  if (!script.walk) {
    const ScenarioBody& target = s.body(script.target_body);
    if (target.remove_at >= 0.0) removal = target.remove_at;
  }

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
  double unused = 0.0;
  finiteMinMax(rec.s, sum.storage_min, unused);
  finiteMinMax(rec.lambda_kp, sum.lambda_kp_min_eig, unused);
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
    sum.worst_rate_excess = std::max(sum.worst_rate_excess, excess);
    if (excess > s.monitor.tolerance) ++sum.consistency_violations;
  }
  if (script.walk) summariseWalk(script, rec, sum);
  std::vector<double> steps;
  steps.reserve(rec.step_time_us.size());
  for (double x : rec.step_time_us)
    if (std::isfinite(x)) steps.push_back(x);
  sum.step_time_median_us = quantile(steps, 0.5);
  sum.step_time_p99_us = quantile(steps, 0.99);
  return sum;
}

}  // namespace passid::planner_bridge
