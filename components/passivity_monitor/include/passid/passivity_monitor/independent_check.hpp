// IndependentCheck: the energy the plant says the controller delivered, against the storage the
// controller declared at its start (eq. 9 with the port of eq. 11 and H >= E_min).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "passid/passivity_monitor/consistency_check.hpp"

namespace passid::passivity_monitor {

/// One RobotState as the plant published it.
struct PlantState {
  std::uint64_t seq = 0;
  double t = 0.0;
  int nj = 0;
  const double* q = nullptr;    ///< joint positions [rad]
  const double* tau = nullptr;  ///< joint torque the plant applied over the step that ended here
  /// false when the plant applied its own safe damping instead of the controller's command
  /// (STATE_DAMPING): that step's energy is not the controller's.
  bool controller_torque = true;
};

/// What the controller declares of its storage (TankState).
struct StorageDeclaration {
  std::uint64_t seq = 0;         ///< the cycle (the state it answered)
  double h = 0.0;                ///< storage H after this cycle [J]
  double port_power = 0.0;       ///< -qdot^T tau of this cycle [W]
  double e_min = 0.0;            ///< the tank's lower bound [J]
  double storage_initial = 0.0;  ///< H before the controller's first cycle [J]
  std::uint64_t first_seq = 0;   ///< the controller's first cycle
};

/// The check at one state.
struct IndependentResult {
  std::uint64_t seq = 0;
  double t = 0.0;
  double work = 0.0;    ///< energy delivered by the controller since the anchor [J]
  double budget = 0.0;  ///< H(anchor) - E_min [J]
  double margin = 0.0;  ///< budget - work: >= 0 when passive [J]
  bool violated = false;
};

struct IndependentTotals {
  std::uint64_t checked = 0;     ///< states whose margin was evaluated
  std::uint64_t violations = 0;  ///< of which margin < -tolerance
  /// The balance against the declared storage: cycles checked, violated (delivered energy not
  /// covered by the storage's decrease, or the storage below E_min, beyond the tolerance), the
  /// largest excess [J] and the smallest G_m - E_min [J].
  std::uint64_t balance_checked = 0, balance_violations = 0;
  double balance_max = 0.0, storage_floor_min = 0.0;
  std::uint64_t unchecked = 0;  ///< states received but not checkable (before an anchor)
  std::uint64_t lost = 0;       ///< states never received inside the observed range
  std::uint64_t stale = 0;      ///< states older than the newest one (ignored)
  std::uint64_t anchors = 0;    ///< 1 + re-anchors after gaps
  double margin_min = 0.0;      ///< smallest margin [J] (0 before any check)
  double work = 0.0;            ///< total delivered energy over all anchored segments [J]
  double unchecked_time = 0.0;  ///< total length of the unchecked intervals [s]
  /// [t_from, t_to] of every interval the check could not cover (the first 64).
  std::vector<std::pair<double, double>> intervals;
  std::uint64_t interval_count = 0;
  bool declared = false;  ///< a storage declaration was received
};

/// W(t) = sum_k tau_k^T (q_k - q_{k-1}) over consecutive states, with tau_k the torque the
/// plant applied over the step that ended at state k: exact for the zero-order hold. The bound
/// is W(t) <= H(0) - E_min, with H(0) the storage the controller declared before its first
/// cycle (first_seq) and E_min the smallest lower bound it ever declared: passivity (eq. 9)
/// with the storage bounded below, whatever the controller says of its storage later. Each
/// declaration m is also held against the energy delivered up to state m (the balance):
/// W(t_m) <= G(0) - G_m, G_m = H_m + qdot_m^T tau_m dt the storage before cycle m paid for its
/// own step: the delivered energy must be covered by the decrease of the declared storage
/// and G_m >= E_min (a storage that does not fall with the energy it gave, or that falls below
/// its floor, is caught). A gap in the states
/// (a lost sample, a non-finite one) ends a segment: the work across it is unknown, the interval
/// is reported as unchecked, and the next segment is anchored at the first declaration it
/// contains, with budget H_m + qdot_m^T tau_m dt - E_min (the storage after cycle m plus the
/// energy it had counted for its own step). Never allocates after construction (but for the
/// first 64 intervals).
class IndependentCheck {
 public:
  explicit IndependentCheck(int capacity = 256, double tolerance = 1e-3);

  void setTolerance(double tolerance) { tolerance_ = tolerance; }
  double tolerance() const { return tolerance_; }

  /// A state in seq order (older ones are counted stale). Returns the result when the state
  /// could be checked, else nullptr.
  const IndependentResult* addState(const PlantState& s);
  /// A TankState. Anchors the current segment when it can; returns how many buffered states
  /// were checked by it.
  int addDeclaration(const StorageDeclaration& d);
  /// End of the run: an unanchored segment is unchecked.
  void finish();

  const IndependentResult& last() const { return last_; }
  /// The last balance: W(t_m) - (G(0) - G_m) [J], <= tolerance when the storage explains it.
  double lastBalance() const { return last_balance_; }
  /// The first violating result (valid when totals().violations > 0).
  const IndependentResult& firstViolation() const { return first_violation_; }
  const IndependentTotals& totals() const { return totals_; }
  bool anchored() const { return anchored_; }

 private:
  struct Entry {
    std::uint64_t seq = 0;
    double t = 0.0;
    double cum = 0.0;  // work since the segment's first state
    bool valid = false;
  };
  Entry* find(std::uint64_t seq);
  bool tryAnchor(const StorageDeclaration& d);
  void evaluate(const Entry& e);
  void unchecked(double from, double to);

  std::vector<Entry> ring_;
  double tolerance_;
  std::vector<double> q_prev_;
  bool started_ = false, prev_valid_ = false, anchored_ = false;
  std::uint64_t last_seq_ = 0, segment_start_ = 0, anchor_seq_ = 0;
  double last_t_ = 0.0, segment_t0_ = 0.0, cum_ = 0.0, base_ = 0.0, budget_h_ = 0.0;
  double e_min_ = 0.0, work_before_ = 0.0, last_checked_t_ = -1.0, step_dt_ = 0.0;
  double last_unchecked_to_ = -1.0, last_balance_ = 0.0;
  bool have_pending_ = false;
  StorageDeclaration pending_;
  IndependentResult last_, first_violation_;
  IndependentTotals totals_;
};

}  // namespace passid::passivity_monitor
