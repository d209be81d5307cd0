// summarise(): the run analysis of the force-contact scenario over recorded samples.
#include "passid/run_analysis/run_analysis.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "passid/wbc/controller.hpp"

namespace passid::run_analysis {

void RunSamples::reserve(std::size_t n) {
  for (auto* v : {&t,
                  &force_desired,
                  &force_measured,
                  &force_filtered,
                  &e_tank,
                  &alpha,
                  &beta,
                  &gamma,
                  &base_height,
                  &port_power,
                  &h,
                  &h_dot,
                  &step_time_us,
                  &s,
                  &s_paper,
                  &lambda_kp,
                  &contact_residual,
                  &base_position_error,
                  &base_orientation_error,
                  &base_velocity_error})
    v->reserve(n);
  for (auto* v : {&com, &tool_position, &base_position, &com_reference, &left_foot, &right_foot,
                  &left_foot_ref, &right_foot_ref})
    v->reserve(n);
  status.reserve(n);
}

namespace {

/// The plan's time of sample k (the controller's when it was not recorded).
double planTime(const RunSamples& rec, std::size_t k) {
  return k < rec.plan_time.size() && std::isfinite(rec.plan_time[k]) ? rec.plan_time[k] : rec.t[k];
}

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

void summariseWalk(const planning::ScriptInfo& script, const RunSamples& rec, RunSummary& sum) {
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

/// The valves, the CoM's height and the recovery after `event` (README.md).
void summariseRecovery(const RunSamples& rec, double event, RunSummary& sum) {
  const int turns =
      turningPoints(rec.gamma, 0.1) + turningPoints(rec.beta, 0.1) + turningPoints(rec.alpha, 0.1);
  const double duration = rec.size() > 1 ? rec.t.back() - rec.t.front() : 0.0;
  sum.valve_reversals_per_s = duration > 0.0 ? turns / duration : 0.0;
  for (double b : rec.beta)
    if (std::isfinite(b)) sum.beta_min = std::min(sum.beta_min, b);
  for (std::size_t k = 0; k < std::min(rec.com.size(), rec.com_reference.size()); ++k) {
    const double dz = std::abs(rec.com[k].z() - rec.com_reference[k].z());
    if (std::isfinite(dz)) sum.com_drop_max = std::max(sum.com_drop_max, dz);
  }
  if (!(event >= 0.0)) return;
  // the last sample after the event that is not recovered: recovered from the next one on
  std::size_t first_good = rec.size();
  for (std::size_t k = rec.size(); k-- > 0 && rec.t[k] >= event;) {
    const bool good = rec.beta[k] >= 0.9 && k < rec.com.size() && k < rec.com_reference.size() &&
                      (rec.com[k] - rec.com_reference[k]).norm() <= 0.01;
    if (!good) break;
    first_good = k;
  }
  if (first_good < rec.size()) sum.recovery_time = std::max(0.0, rec.t[first_good] - event);
}

/// RMS of the finite entries; -1 when there are none.
double rmsOf(const std::vector<double>& x) {
  double acc = 0.0;
  int count = 0;
  for (double e : x)
    if (std::isfinite(e)) acc += e * e, ++count;
  return count ? std::sqrt(acc / count) : -1.0;
}

}  // namespace

void addBaseErrors(RunSamples& rec, const Eigen::Matrix<double, 7, 1>& truth_q,
                   const Eigen::Matrix<double, 6, 1>& truth_v,
                   const Eigen::Matrix<double, 7, 1>& estimate_q,
                   const Eigen::Matrix<double, 6, 1>& estimate_v, bool estimated) {
  const double nan = std::nan("");
  if (!estimated) {
    for (auto* v :
         {&rec.base_position_error, &rec.base_orientation_error, &rec.base_velocity_error})
      v->push_back(nan);
    return;
  }
  const auto quat = [](const Eigen::Matrix<double, 7, 1>& q) {
    return Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
  };
  const Eigen::Quaterniond qt = quat(truth_q), qe = quat(estimate_q);
  rec.base_position_error.push_back((estimate_q.head<3>() - truth_q.head<3>()).norm());
  rec.base_orientation_error.push_back(qt.angularDistance(qe));
  rec.base_velocity_error.push_back(
      (qe * Eigen::Vector3d(estimate_v.head<3>()) - qt * Eigen::Vector3d(truth_v.head<3>()))
          .norm());
}

int turningPoints(const std::vector<double>& x, double swing) {
  int turns = 0, direction = 0;  // +1 rising, -1 falling, 0 not yet known
  double extreme = std::nan(""), start = std::nan("");
  for (double v : x) {
    if (!std::isfinite(v)) continue;
    if (!std::isfinite(start)) {
      start = extreme = v;
      continue;
    }
    if (direction == 0) {
      if (std::abs(v - start) >= swing) direction = v > start ? 1 : -1, extreme = v;
      continue;
    }
    if ((direction > 0 && v > extreme) || (direction < 0 && v < extreme)) {
      extreme = v;
    } else if (std::abs(v - extreme) >= swing) {
      ++turns;  // the extreme was a turning point
      direction = -direction;
      extreme = v;
    }
  }
  return turns;
}

RunSummary summarise(const scenario::Scenario& s, const planning::ScriptInfo& script,
                     const RunSamples& rec, const RunEvents& events) {
  RunSummary sum;
  sum.mode = s.mode;
  sum.cycles = static_cast<int>(rec.size());
  double removal = s.duration;
  if (!script.walk) {
    const scenario::ScenarioBody& target = s.body(script.target_body);
    if (target.remove_at >= 0.0) removal = target.remove_at;
  }

  auto rms = [&](double level) {
    double acc = 0.0;
    int count = 0;
    for (const planning::ForcePlateau& p : script.plateaus) {
      if (std::abs(p.force - level) > 1e-9) continue;
      // the plateau in the plan's time, up to the removal in the controller's
      const double a = p.t_start + s.monitor.force_settle;
      for (std::size_t k = 0; k < rec.size(); ++k)
        if (planTime(rec, k) >= a && planTime(rec, k) < p.t_end && rec.t[k] < removal) {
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
  finiteMinMax(rec.s_paper, sum.storage_paper_min, unused);
  for (std::size_t k = 0; k < rec.contact_residual.size(); ++k)
    if (rec.status[k] == static_cast<int>(wbc::StepStatus::Ok) &&
        std::isfinite(rec.contact_residual[k]))
      sum.contact_residual_max = std::max(sum.contact_residual_max, rec.contact_residual[k]);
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
  sum.base_position_error_rms = rmsOf(rec.base_position_error);
  sum.base_orientation_error_rms = rmsOf(rec.base_orientation_error);
  sum.base_velocity_error_rms = rmsOf(rec.base_velocity_error);
  // the draining task ends: the force task removed at the loss's detection, the walk completed
  // (its plan's end, reached in the plan's time)
  double end = events.contact_loss_time;
  if (script.walk) {
    end = -1.0;
    for (std::size_t k = 0; k < rec.size() && end < 0.0; ++k)
      if (planTime(rec, k) >= script.walk_plan.t_end) end = rec.t[k];
  }
  summariseRecovery(rec, end, sum);
  std::vector<double> steps;
  steps.reserve(rec.step_time_us.size());
  for (double x : rec.step_time_us)
    if (std::isfinite(x)) steps.push_back(x);
  sum.step_time_median_us = quantile(steps, 0.5);
  sum.step_time_p99_us = quantile(steps, 0.99);
  return sum;
}

void writeCsv(const std::string& path, const RunSamples& r) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "t,force_desired,force_measured,force_filtered,e_tank,alpha,beta,gamma,base_height,port_"
       "power,h,h_dot,"
       "step_time_us,com_x,com_y,com_z,tool_x,tool_y,tool_z,status";
  const char* walk_columns[] = {"base", "com_ref", "lf", "rf", "lf_ref", "rf_ref"};
  for (const char* c : walk_columns) f << ',' << c << "_x," << c << "_y," << c << "_z";
  f << '\n';
  auto at = [](const std::vector<Eigen::Vector3d>& v, std::size_t k) {
    return k < v.size() ? v[k] : Eigen::Vector3d::Constant(std::nan(""));
  };
  for (std::size_t k = 0; k < r.size(); ++k) {
    f << r.t[k] << ',' << r.force_desired[k] << ',' << r.force_measured[k] << ','
      << r.force_filtered[k] << ',' << r.e_tank[k] << ',' << r.alpha[k] << ',' << r.beta[k] << ','
      << r.gamma[k] << ',' << r.base_height[k] << ',' << r.port_power[k] << ',' << r.h[k] << ','
      << r.h_dot[k] << ',' << r.step_time_us[k] << ',' << r.com[k].x() << ',' << r.com[k].y() << ','
      << r.com[k].z() << ',' << r.tool_position[k].x() << ',' << r.tool_position[k].y() << ','
      << r.tool_position[k].z() << ',' << r.status[k];
    for (const auto* v : {&r.base_position, &r.com_reference, &r.left_foot, &r.right_foot,
                          &r.left_foot_ref, &r.right_foot_ref}) {
      const Eigen::Vector3d x = at(*v, k);
      f << ',' << x.x() << ',' << x.y() << ',' << x.z();
    }
    f << '\n';
  }
}

std::string describe(const RunSummary& s) {
  std::ostringstream o;
  o << "mode " << s.mode << ", " << s.cycles << " cycles, wall " << s.wall_time_s << " s\n"
    << "fell: "
    << (s.fell ? "yes at " + std::to_string(s.fall_time) + " s (" + s.fall_reason + ")"
               : std::string("no"))
    << ", min base height " << s.min_base_height << " m\n";
  if (s.walk)
    o << "walk: " << s.steps_planned << " steps planned, base travelled " << s.distance_x
      << " m; CoM tracking RMS " << s.com_rms << " m, feet " << s.feet_rms << " m; beta at 0 for "
      << s.beta_zero_time << " s\n";
  else
    o << "force RMS: 10 N plateau " << s.force_rms_10n << " N, 30 N plateau " << s.force_rms_30n
      << " N\n"
      << "contact loss: " << (s.contact_loss_time >= 0.0 ? "detected at " : "not detected")
      << (s.contact_loss_time >= 0.0 ? std::to_string(s.contact_loss_time) + " s, delay " +
                                           std::to_string(s.contact_loss_detect_delay) + " s (" +
                                           s.contact_loss_reason + ")"
                                     : std::string())
      << "\n";
  if (s.base_position_error_rms >= 0.0)
    o << "base estimate error RMS: position " << s.base_position_error_rms << " m, orientation "
      << s.base_orientation_error_rms << " rad, velocity " << s.base_velocity_error_rms << " m/s\n";
  o << "passivity, independent: " << s.independent_violations << " violations of "
    << s.independent_checked << " states, margin min " << s.independent_margin_min
    << " J, delivered " << s.independent_work << " J, unchecked " << s.unchecked_time << " s\n"
    << "passivity, balance against the declared storage: " << s.balance_violations
    << " violations, max " << s.balance_max << " J, storage - E_min min " << s.storage_floor_min
    << " J\n"
    << "passivity, consistency: " << s.consistency_violations << " violations (worst excess "
    << s.worst_rate_excess << " W); S min " << s.storage_min << " J, min eig sym(Lambda Kp) "
    << s.lambda_kp_min_eig << "\n"
    << "tank: [" << s.tank_min << ", " << s.tank_max << "] J; valves: " << s.valve_reversals_per_s
    << " reversals/s, beta min " << s.beta_min << "; recovery " << s.recovery_time
    << " s, CoM height error max " << s.com_drop_max << " m\n"
    << "fallbacks " << s.fallbacks << ", bad states " << s.bad_states << "; step time median "
    << s.step_time_median_us << " us, p99 " << s.step_time_p99_us << " us\n";
  return o.str();
}

}  // namespace passid::run_analysis
