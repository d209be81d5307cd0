// GainRamps: runtime gain changes ramped and priced against the tank (README.md).
#include "passid/control/gain_ramps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace passid::control {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void GainRamps::configure(wbc::Controller& controller, const std::vector<std::string>& tasks) {
  controller_ = &controller;
  ramps_.clear();
  ramps_.reserve(tasks.size());
  for (const auto& name : tasks) {
    wbc::MotionTask* task = controller.task(name);
    if (task == nullptr) continue;
    Ramp r;
    r.name = name;
    r.task = task;
    r.kp0 = r.kp1 = r.kp = task->kpFull();
    r.kd0 = r.kd1 = r.kd = task->kdFull();
    r.w0 = r.w1 = task->weight();
    ramps_.push_back(std::move(r));
  }
  finished_count_ = 0;
  have_t_ = false;
}

GainRamps::Ramp* GainRamps::find(const std::string& task) {
  for (auto& r : ramps_)
    if (r.name == task) return &r;
  return nullptr;
}
const GainRamps::Ramp* GainRamps::find(const std::string& task) const {
  for (const auto& r : ramps_)
    if (r.name == task) return &r;
  return nullptr;
}

const Eigen::VectorXd& GainRamps::targetKp(const std::string& task) const {
  const Ramp* r = find(task);
  if (r == nullptr) throw std::out_of_range("gain ramps: no task " + task);
  return r->active ? r->kp1 : r->task->kpFull();
}
const Eigen::VectorXd& GainRamps::targetKd(const std::string& task) const {
  const Ramp* r = find(task);
  if (r == nullptr) throw std::out_of_range("gain ramps: no task " + task);
  return r->active ? r->kd1 : r->task->kdFull();
}
double GainRamps::targetWeight(const std::string& task) const {
  const Ramp* r = find(task);
  if (r == nullptr) throw std::out_of_range("gain ramps: no task " + task);
  return r->active ? r->w1 : r->task->weight();
}
bool GainRamps::ramping(const std::string& task) const {
  const Ramp* r = find(task);
  return r != nullptr && r->active;
}

// S = 1/2 e^T Lambda Kp e (eq. 12) is linear in Kp: raising the Kp rows of one task by at most
// a factor r raises S by 1/2 e^T Lambda (dKp) e, which is (r - 1) S if all of S were that
// task's. The task's own share needs Lambda, which the controller does not expose, so the
// whole S of the last step is used (README.md: an estimate at the current error, not a bound;
// the pause near E_min is the safety net). A weight changes Lambda through the weighted
// pseudo-inverse; it is priced the same way with r = max(w'/w, w/w').
double GainRamps::estimateCost(const std::string& task, const Eigen::VectorXd& kp,
                               double weight) const {
  const Ramp* r = find(task);
  if (r == nullptr || controller_ == nullptr) return kInf;
  const Eigen::VectorXd& kp_now = r->task->kpFull();
  const double w_now = r->task->weight();
  double ratio_kp = 1.0;
  for (Eigen::Index i = 0; i < kp.size(); ++i) {
    if (kp[i] <= kp_now[i] + 1e-12) continue;
    if (kp_now[i] <= 0.0) return kInf;  // from 0: no share of S to scale
    ratio_kp = std::max(ratio_kp, kp[i] / kp_now[i]);
  }
  double ratio_w = 1.0;
  if (std::abs(weight - w_now) > 1e-12 * std::max(1.0, std::abs(w_now))) {
    if (weight <= 0.0 || w_now <= 0.0) return kInf;
    ratio_w = std::max(weight / w_now, w_now / weight);
  }
  const double s = std::max(0.0, controller_->output().tank.s);
  return (ratio_kp - 1.0) * s + (ratio_w - 1.0) * s;
}

double GainRamps::remainingCost(const Ramp* except) const {
  double sum = 0.0;
  for (const auto& r : ramps_) {
    if (!r.active || &r == except || r.duration <= 0.0) continue;
    sum += r.estimate * std::max(0.0, 1.0 - r.elapsed / r.duration);
  }
  return sum;
}

std::string GainRamps::request(const std::string& task, const Eigen::VectorXd* kp,
                               const Eigen::VectorXd* kd, const double* weight,
                               std::string& detail) {
  Ramp* r = find(task);
  if (r == nullptr || controller_ == nullptr) return "task '" + task + "' has no gains to change";
  if (!r->active) {  // the targets are the values in force
    r->kp1 = r->task->kpFull();
    r->kd1 = r->task->kdFull();
    r->w1 = r->task->weight();
  }
  const Eigen::VectorXd kp_target = kp != nullptr ? *kp : r->kp1;
  const Eigen::VectorXd kd_target = kd != nullptr ? *kd : r->kd1;
  const double w_target = weight != nullptr ? *weight : r->w1;
  if (kp_target.size() != r->kp1.size() || kd_target.size() != r->kd1.size())
    return "task '" + task + "' has " + std::to_string(r->kp1.size()) + " gain rows";

  const bool passive = controller_->settings().mode == wbc::ControllerMode::Passive;
  std::ostringstream how;
  how.precision(4);
  if (!passive) {
    r->active = r->finishing = false;
    r->kp1 = r->kp = kp_target;
    r->kd1 = r->kd = kd_target;
    r->w1 = w_target;
    r->task->setGains(r->kp, r->kd);
    r->task->setWeight(r->w1);
    detail = "applied at once (classic mode makes no passivity claim)";
    return "";
  }
  const double estimate = estimateCost(task, kp_target, w_target);
  const auto& tank = controller_->tank();
  const double committed = remainingCost(r);
  const double available = tank.energy() - tank.parameters().e_min - settings.margin_j - committed;
  if (!std::isfinite(estimate)) {
    return "a Kp rising from 0 or a weight from/to 0 changes the stored energy S (eq. 12) by an "
           "amount that cannot be priced from S; refused in passive mode (classic applies it)";
  }
  if (estimate > available) {
    how << "the tank cannot pay the estimated storage increase of " << estimate
        << " J (E_tank - E_min - margin - running ramps = " << available
        << " J); the old value is kept";
    return how.str();
  }
  r->kp0 = r->task->kpFull();
  r->kd0 = r->task->kdFull();
  r->w0 = r->task->weight();
  r->kp1 = kp_target;
  r->kd1 = kd_target;
  r->w1 = w_target;
  r->estimate = estimate;
  r->corrections = 0.0;
  r->paused_cycles = 0;
  r->elapsed = 0.0;
  r->duration = settings.time_s;
  r->started_t = last_t_;
  r->finishing = r->finished = false;
  if (settings.time_s <= 0.0) {
    r->active = false;
    r->kp = r->kp1;
    r->kd = r->kd1;
    r->task->setGains(r->kp, r->kd);
    r->task->setWeight(r->w1);
    how << "applied at once (gains.ramp_time = 0), estimated tank cost " << estimate << " J of "
        << available << " J available";
  } else {
    r->active = true;
    how << "ramped over " << settings.time_s << " s ("
        << (settings.smoothstep ? "smoothstep" : "linear") << "), estimated tank cost " << estimate
        << " J of " << available << " J available";
  }
  detail = how.str();
  return "";
}

void GainRamps::setCurrent(Ramp& r) {
  const double u = r.duration > 0.0 ? std::clamp(r.elapsed / r.duration, 0.0, 1.0) : 1.0;
  const double f = settings.smoothstep ? u * u * (3.0 - 2.0 * u) : u;
  r.kp = r.kp0 + f * (r.kp1 - r.kp0);  // same sizes: no allocation
  r.kd = r.kd0 + f * (r.kd1 - r.kd0);
  r.task->setGains(r.kp, r.kd);
  r.task->setWeight(r.w0 + f * (r.w1 - r.w0));
}

void GainRamps::advance(double t) {
  if (controller_ == nullptr) return;
  const double dt = have_t_ ? std::clamp(t - last_t_, 0.0, 0.1) : 0.0;
  last_t_ = t;
  have_t_ = true;
  const double correction = controller_->output().tank.storage_correction;
  const auto& tank = controller_->tank();
  const bool near_empty = controller_->settings().mode == wbc::ControllerMode::Passive &&
                          tank.energy() - tank.parameters().e_min < settings.margin_j;
  for (auto& r : ramps_) {
    if (r.finishing) {  // the last step ran with the final values: book it, then report
      r.corrections += correction;
      r.finishing = false;
      r.finished = true;
      ++finished_count_;
      continue;
    }
    if (!r.active) continue;
    r.corrections += correction;
    if (near_empty && r.estimate > 0.0) {
      ++r.paused_cycles;
      continue;
    }
    r.elapsed += dt;
    setCurrent(r);
    if (r.elapsed >= r.duration) {
      r.active = false;
      r.finishing = true;
    }
  }
}

std::vector<std::string> GainRamps::takeFinished() {
  std::vector<std::string> out;
  for (auto& r : ramps_) {
    if (!r.finished) continue;
    r.finished = false;
    std::ostringstream s;
    s.precision(4);
    s << "tasks." << r.name << ": ramp of " << r.duration << " s done at t=" << last_t_
      << " s (paused " << r.paused_cycles << " cycles near E_min), estimated cost " << r.estimate
      << " J, storage corrections paid meanwhile " << (r.corrections == 0.0 ? 0.0 : -r.corrections)
      << " J (all causes)";
    out.push_back(s.str());
  }
  finished_count_ = 0;
  return out;
}

}  // namespace passid::control
