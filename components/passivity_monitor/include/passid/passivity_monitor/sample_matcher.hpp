// SampleMatcher: pairs RobotState, JointCommand and TankState by seq in a preallocated ring.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "passid/passivity_monitor/consistency_check.hpp"

namespace passid::passivity_monitor {

/// The three parts of one cycle arrive on three topics in any interleaving; a cycle is handed
/// on (in seq order) once all three are there. The ring holds `capacity` consecutive seqs: a
/// part whose seq is `capacity` or more past the oldest pending one pushes that one out, and
/// an incomplete cycle pushed out is counted as missing (a seq with no part at all, inside the
/// observed range, too). Parts older than the cycles already handed on are counted as stale.
/// The ring is allocated once by the constructor; adding a part never allocates.
class SampleMatcher {
 public:
  explicit SampleMatcher(int capacity = 256);

  /// Each add* hands the cycles it completes (and those it pushes out complete) to
  /// sink(const CycleInput&), in seq order.
  template <class Sink>
  void addState(std::uint64_t seq, double t, int nj, const double* v, Sink&& sink) {
    if (Slot* s = slotFor(seq, sink)) {
      s->t = t;
      s->nj_state = nj;
      copy(s->qdot, nj, v);
      s->have |= kState;
    }
    drain(sink);
  }
  template <class Sink>
  void addCommand(std::uint64_t seq, int nj, const double* tau, Sink&& sink) {
    if (Slot* s = slotFor(seq, sink)) {
      s->nj_cmd = nj;
      copy(s->tau, nj, tau);
      s->have |= kCommand;
    }
    drain(sink);
  }
  template <class Sink>
  void addTank(std::uint64_t seq, const TankSample& tank, Sink&& sink) {
    if (Slot* s = slotFor(seq, sink)) {
      s->tank = tank;
      s->have |= kTank;
    }
    drain(sink);
  }
  /// End of the run: hands on every complete cycle; the incomplete ones before the newest
  /// complete cycle are missing, those after it were still in flight (pendingAtEnd).
  template <class Sink>
  void finish(Sink&& sink) {
    if (!started_) return;
    std::uint64_t last_complete = next_;
    bool any = false;
    for (std::uint64_t q = next_; q <= newest_; ++q)
      if (complete(q)) {
        last_complete = q;
        any = true;
      }
    if (any)
      while (next_ <= last_complete) popHead(sink);
    for (std::uint64_t q = next_; q <= newest_; ++q)
      if (slot(q).seq == q && slot(q).have != 0) ++pending_at_end_;
    next_ = newest_ + 1;
  }

  std::uint64_t missing() const { return missing_; }
  std::uint64_t stale() const { return stale_; }
  std::uint64_t invalid() const { return invalid_; }  ///< nj out of range or state/command differ
  std::uint64_t pendingAtEnd() const { return pending_at_end_; }
  std::uint64_t matched() const { return matched_; }
  int capacity() const { return static_cast<int>(slots_.size()); }

 private:
  static constexpr unsigned kState = 1, kCommand = 2, kTank = 4, kAll = 7;
  struct Slot {
    std::uint64_t seq = 0;
    unsigned have = 0;
    double t = 0.0;
    int nj_state = 0, nj_cmd = 0;
    std::array<double, kMaxJoints> qdot{}, tau{};
    TankSample tank;
  };

  Slot& slot(std::uint64_t seq) { return slots_[seq % slots_.size()]; }
  bool complete(std::uint64_t seq) { return slot(seq).seq == seq && slot(seq).have == kAll; }
  static void copy(std::array<double, kMaxJoints>& to, int nj, const double* from) {
    const int n = nj < 0 ? 0 : (nj > kMaxJoints ? kMaxJoints : nj);
    for (int i = 0; i < n; ++i) to[i] = from[i];
  }

  template <class Sink>
  void popHead(Sink& sink) {
    Slot& s = slot(next_);
    if (s.seq == next_ && s.have == kAll) {
      if (s.nj_state != s.nj_cmd || s.nj_state <= 0 || s.nj_state > kMaxJoints) {
        ++invalid_;
      } else {
        CycleInput in;
        in.seq = s.seq;
        in.t = s.t;
        in.nj = s.nj_state;
        in.qdot = s.qdot.data();
        in.tau = s.tau.data();
        in.tank = s.tank;
        ++matched_;
        sink(static_cast<const CycleInput&>(in));
      }
    } else {
      ++missing_;
    }
    s.have = 0;
    ++next_;
  }

  template <class Sink>
  void drain(Sink& sink) {
    while (started_ && next_ <= newest_ && complete(next_)) popHead(sink);
  }

  /// The slot of seq, or nullptr for a stale part; pushes out what the ring cannot hold.
  template <class Sink>
  Slot* slotFor(std::uint64_t seq, Sink& sink) {
    const std::uint64_t cap = slots_.size();
    if (!started_) {
      started_ = true;
      next_ = newest_ = seq;
    } else if (seq < next_) {
      // before anything was handed on, an earlier start is still welcome
      if (matched_ + missing_ + invalid_ == 0 && newest_ - seq < cap) {
        next_ = seq;
      } else {
        ++stale_;
        return nullptr;
      }
    } else if (seq > newest_) {
      newest_ = seq;
      while (newest_ - next_ >= cap) popHead(sink);
    }
    Slot& s = slot(seq);
    if (s.seq != seq) {
      s.seq = seq;
      s.have = 0;
    }
    return &s;
  }

  std::vector<Slot> slots_;
  bool started_ = false;
  std::uint64_t next_ = 0, newest_ = 0;
  std::uint64_t missing_ = 0, stale_ = 0, invalid_ = 0, pending_at_end_ = 0, matched_ = 0;
};

}  // namespace passid::passivity_monitor
