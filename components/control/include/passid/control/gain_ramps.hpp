// Passivity-preserving runtime gain changes (README.md, "Runtime gain changes"): a change of a
// task's Kp, Kd or weight is ramped from the value in force to the new one; the controller's
// tank pays the storage change each cycle (storage_correction), a change the tank cannot pay is
// refused up front, and a ramp pauses while the tank is within a margin of E_min.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "passid/wbc/controller.hpp"

namespace passid::control {

struct GainRampSettings {
  double time_s = 1.0;     ///< ramp duration (gains.ramp_time); 0: at once
  bool smoothstep = true;  ///< 3u^2 - 2u^3 (zero rate at both ends), else linear
  double margin_j = 0.2;   ///< ramps pause while E_tank - E_min < margin (gains.ramp_margin)
};

class GainRamps {
 public:
  /// One ramp per motion task of `controller` named in `tasks` (allocates: configuration only).
  /// Any ramp in progress is dropped (a rebuilt controller starts from its configured gains).
  void configure(wbc::Controller& controller, const std::vector<std::string>& tasks);

  /// A validated change of task `task` (nullptr: that gain keeps its target). Passive mode:
  /// priced, refused with the reason when the tank cannot pay, else ramped; classic mode: at
  /// once. Returns "" when accepted (`detail`: how), else the reason. Between cycles.
  std::string request(const std::string& task, const Eigen::VectorXd* kp, const Eigen::VectorXd* kd,
                      const double* weight, std::string& detail);

  /// Each cycle, before the step: books the last step's storage correction on the running ramps,
  /// then advances them by the sim time since the last call (paused near E_min). Allocation-free.
  void advance(double t);

  /// The values a task's gains reach at the end of its ramp (what the parameters report).
  const Eigen::VectorXd& targetKp(const std::string& task) const;
  const Eigen::VectorXd& targetKd(const std::string& task) const;
  double targetWeight(const std::string& task) const;
  bool ramping(const std::string& task) const;

  /// Ramps that ended since the last call, one line each (allocates: call off the step).
  std::vector<std::string> takeFinished();
  bool anyFinished() const { return finished_count_ > 0; }

  /// Estimated tank energy of changing the task's gains from their current to the given values
  /// at the last step's S (README.md): >= 0, +inf when it cannot be priced.
  double estimateCost(const std::string& task, const Eigen::VectorXd& kp, double weight) const;

  GainRampSettings settings;

 private:
  struct Ramp {
    std::string name;
    wbc::MotionTask* task = nullptr;
    Eigen::VectorXd kp0, kd0, kp1, kd1, kp, kd;  // start, target, current (preallocated)
    double w0 = 0.0, w1 = 0.0;
    double elapsed = 0.0, duration = 0.0;
    double estimate = 0.0;     // J, at acceptance
    double corrections = 0.0;  // J, sum of storage_correction over the ramp (all causes)
    double started_t = 0.0;
    long paused_cycles = 0;
    bool active = false, finishing = false, finished = false;
  };
  Ramp* find(const std::string& task);
  const Ramp* find(const std::string& task) const;
  double remainingCost(const Ramp* except) const;
  void setCurrent(Ramp& r);

  wbc::Controller* controller_ = nullptr;
  std::vector<Ramp> ramps_;
  double last_t_ = 0.0;
  bool have_t_ = false;
  int finished_count_ = 0;
};

}  // namespace passid::control
