// Plausible sequence numbers on a received stream: a sample far ahead of the stream is a buggy
// or hostile peer's, refused rather than adopted (adopting it would make every real one stale).
#pragma once

#include <cstdint>

namespace passid::dds {

/// A seq more than this ahead of the newest accepted one is implausible: a minute of a 1 kHz
/// stream (a real gap that long is a dead stream, not a burst of losses).
inline constexpr std::uint64_t kMaxSeqJump = 60000;

/// One stream's gate (not thread-safe: the caller's reader thread or lock). Older seqs pass (the
/// caller decides what a repeat or a stale sample means); the first sample sets the stream.
class SeqGate {
 public:
  explicit SeqGate(std::uint64_t max_jump = kMaxSeqJump) : max_jump_(max_jump) {}
  /// True when `seq` may be taken; false (counted) when it is more than max_jump ahead.
  bool accept(std::uint64_t seq) {
    if (started_ && seq > newest_ && seq - newest_ > max_jump_) {
      ++implausible_;
      return false;
    }
    if (!started_ || seq > newest_) newest_ = seq;
    started_ = true;
    return true;
  }
  std::uint64_t implausible() const { return implausible_; }

 private:
  std::uint64_t max_jump_, newest_ = 0, implausible_ = 0;
  bool started_ = false;
};

}  // namespace passid::dds
