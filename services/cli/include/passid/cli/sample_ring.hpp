// A bounded, preallocated queue of DDS samples: the listener pushes copies, one thread drains.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

namespace passid::cli {

/// Single consumer, producers serialised by a mutex that only guards the copy into a free slot
/// (never held during disk I/O). A push into a full ring drops the sample and counts it.
template <class T>
class SampleRing {
 public:
  /// `prototype` sizes every slot (e.g. sequences reserved to their bound), so that assigning a
  /// sample into a slot does not allocate.
  SampleRing(std::size_t capacity, const T& prototype) : slots_(capacity, prototype) {}

  bool push(const T& sample) {
    std::lock_guard<std::mutex> lock(push_mutex_);
    const std::uint64_t t = tail_.load(std::memory_order_relaxed);
    if (t - head_.load(std::memory_order_acquire) >= slots_.size()) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[t % slots_.size()] = sample;
    tail_.store(t + 1, std::memory_order_release);
    return true;
  }

  /// Calls f(sample) for every queued sample, in order; returns how many.
  template <class F>
  std::size_t drain(F&& f) {
    std::size_t n = 0;
    std::uint64_t h = head_.load(std::memory_order_relaxed);
    const std::uint64_t t = tail_.load(std::memory_order_acquire);
    for (; h < t; ++h, ++n) {
      f(slots_[h % slots_.size()]);
      head_.store(h + 1, std::memory_order_release);
    }
    return n;
  }

  std::uint64_t pushed() const { return tail_.load(); }
  std::uint64_t dropped() const { return dropped_.load(); }
  std::size_t capacity() const { return slots_.size(); }

 private:
  std::vector<T> slots_;
  std::mutex push_mutex_;
  std::atomic<std::uint64_t> head_{0}, tail_{0}, dropped_{0};
};

}  // namespace passid::cli
