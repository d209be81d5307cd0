// IndependentCheck: exact port energy from consecutive plant states, held against the
// declared storage (eq. 9, 11), with gaps reported as unchecked intervals.
#include "passid/passivity_monitor/independent_check.hpp"

#include <algorithm>
#include <cmath>

namespace passid::passivity_monitor {

IndependentCheck::IndependentCheck(int capacity, double tolerance)
    : ring_(static_cast<std::size_t>(std::max(2, capacity))),
      tolerance_(tolerance),
      q_prev_(kMaxJoints, 0.0) {
  totals_.intervals.reserve(64);
}

IndependentCheck::Entry* IndependentCheck::find(std::uint64_t seq) {
  Entry& e = ring_[seq % ring_.size()];
  return e.valid && e.seq == seq ? &e : nullptr;
}

void IndependentCheck::unchecked(double from, double to) {
  if (!(to > from)) return;
  totals_.unchecked_time += to - from;
  if (from <= last_unchecked_to_ && totals_.interval_count > 0) {  // continues the last one
    if (totals_.interval_count <= totals_.intervals.size()) totals_.intervals.back().second = to;
  } else {
    ++totals_.interval_count;
    if (totals_.intervals.size() < 64) totals_.intervals.emplace_back(from, to);
  }
  last_unchecked_to_ = to;
}

const IndependentResult* IndependentCheck::addState(const PlantState& s) {
  if (started_ && s.seq <= last_seq_) {
    ++totals_.stale;
    return nullptr;
  }
  const int nj = std::clamp(s.nj, 0, kMaxJoints);
  bool finite = nj > 0 && std::isfinite(s.t);
  for (int i = 0; i < nj && finite; ++i) finite = std::isfinite(s.q[i]) && std::isfinite(s.tau[i]);
  const bool consecutive = started_ && prev_valid_ && s.seq == last_seq_ + 1;
  if (started_ && s.seq > last_seq_ + 1) totals_.lost += s.seq - last_seq_ - 1;
  if (!finite || !consecutive) {
    // A new segment: the energy across the gap (or a bad sample) is unknown.
    if (started_ && anchored_) {
      work_before_ += last_.work;
      unchecked(last_checked_t_, s.t);
    } else if (started_ && totals_.anchors > 0) {
      unchecked(segment_t0_, s.t);  // a segment that never found its anchor
      totals_.unchecked += last_seq_ - segment_start_ + 1;
    }
    anchored_ = false;
    segment_start_ = s.seq;
    segment_t0_ = s.t;
    cum_ = 0.0;
  } else {
    step_dt_ = s.t - last_t_;
  }
  if (finite && consecutive && s.controller_torque) {
    double dw = 0.0;
    for (int i = 0; i < nj; ++i) dw += s.tau[i] * (s.q[i] - q_prev_[static_cast<std::size_t>(i)]);
    cum_ += dw;
  }
  started_ = true;
  last_seq_ = s.seq;
  last_t_ = s.t;
  prev_valid_ = finite;
  if (finite)
    for (int i = 0; i < nj; ++i) q_prev_[static_cast<std::size_t>(i)] = s.q[i];
  Entry& e = ring_[s.seq % ring_.size()];
  e = Entry{s.seq, s.t, cum_, finite};
  if (!finite) return nullptr;  // counted with its segment
  if (!anchored_ && have_pending_ && tryAnchor(pending_))
    return last_.seq == s.seq ? &last_ : nullptr;
  if (!anchored_) return nullptr;
  evaluate(e);
  return &last_;
}

int IndependentCheck::addDeclaration(const StorageDeclaration& d) {
  e_min_ = totals_.declared ? std::min(e_min_, d.e_min) : d.e_min;
  totals_.declared = true;
  if (anchored_) {
    // The balance at cycle m: the work up to state m against the declared storage's decrease.
    if (d.seq >= anchor_seq_ && d.seq <= last_seq_)
      if (const Entry* e = find(d.seq)) {
        const double g = d.h - d.port_power * step_dt_;
        last_balance_ = (e->cum - base_) - (budget_h_ - g);
        IndependentTotals& s = totals_;
        const double floor = g - e_min_;
        const bool first = s.balance_checked == 0;
        s.balance_max = first ? last_balance_ : std::max(s.balance_max, last_balance_);
        s.storage_floor_min = first ? floor : std::min(s.storage_floor_min, floor);
        ++s.balance_checked;
        if (!(last_balance_ <= tolerance_) || !(floor >= -tolerance_)) ++s.balance_violations;
      }
    return 0;
  }
  const std::uint64_t before = totals_.checked;
  if (!tryAnchor(d)) {
    pending_ = d;  // its state may not have arrived yet
    have_pending_ = true;
  }
  return static_cast<int>(totals_.checked - before);
}

bool IndependentCheck::tryAnchor(const StorageDeclaration& d) {
  if (!started_) return false;
  const Entry* at = nullptr;
  double budget_h = 0.0;
  // At the controller's start: its declared initial storage, work counted from its first step.
  if (totals_.anchors == 0 && d.first_seq >= segment_start_ && d.first_seq <= last_seq_)
    if ((at = find(d.first_seq)) != nullptr) budget_h = d.storage_initial;
  if (at == nullptr) {
    if (d.seq < segment_start_ || d.seq > last_seq_) {
      if (d.seq < segment_start_) have_pending_ = false;  // older than this segment: useless
      return false;
    }
    at = find(d.seq);
    if (at == nullptr) return false;
    const Entry* next = find(d.seq + 1);
    const double dt = next != nullptr ? next->t - at->t : step_dt_;
    budget_h = d.h - d.port_power * dt;  // H_m plus the energy cycle m counted for its step
  }
  have_pending_ = false;
  anchored_ = true;
  anchor_seq_ = at->seq;
  base_ = at->cum;
  budget_h_ = budget_h;
  ++totals_.anchors;
  // The part of the segment before the anchor could not be checked (not the time before the
  // controller's own first cycle: nothing of it was the controller's).
  if (!(totals_.anchors == 1 && at->seq == d.first_seq)) {
    unchecked(segment_t0_, at->t);
    totals_.unchecked += at->seq - segment_start_;
  }
  last_checked_t_ = at->t;
  for (std::uint64_t k = at->seq + 1; k <= last_seq_; ++k)
    if (const Entry* e = find(k)) evaluate(*e);
  return true;
}

void IndependentCheck::evaluate(const Entry& e) {
  IndependentResult& r = last_;
  r.seq = e.seq;
  r.t = e.t;
  r.work = e.cum - base_;
  r.budget = budget_h_ - e_min_;
  r.margin = r.budget - r.work;
  r.violated = !(r.margin >= -tolerance_);
  IndependentTotals& s = totals_;
  s.margin_min = s.checked == 0 ? r.margin : std::min(s.margin_min, r.margin);
  ++s.checked;
  if (r.violated) {
    if (s.violations == 0) first_violation_ = r;
    ++s.violations;
  }
  s.work = work_before_ + r.work;
  last_checked_t_ = e.t;
}

void IndependentCheck::finish() {
  if (started_ && !anchored_ && totals_.anchors > 0) {
    unchecked(segment_t0_, last_t_);
    totals_.unchecked += last_seq_ - segment_start_ + 1;
  }
}

}  // namespace passid::passivity_monitor
