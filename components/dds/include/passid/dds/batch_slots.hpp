// Appends samples to a batch message's sequence and empties it again without heap allocation.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace passid::dds {

/// A batch message's sequence (std::vector<T> in the generated types) filled one sample at a
/// time in the 1 kHz loop. Its elements keep their own buffers (a ControllerStatus's task
/// names) in a pool: moved into the sequence on append, moved back on clear, so neither
/// allocates once the pool's elements are as large as the samples.
template <class T>
class BatchSlots {
 public:
  BatchSlots(std::vector<T>& sequence, std::size_t capacity, const T& prototype)
      : sequence_(sequence), pool_(capacity, prototype) {
    sequence_.clear();
    sequence_.reserve(capacity);
  }
  std::size_t size() const { return sequence_.size(); }
  bool full() const { return sequence_.size() == pool_.size(); }
  /// Copies `sample` to the end of the sequence; false (nothing done) when it is full.
  bool append(const T& sample) {
    if (full()) return false;
    sequence_.push_back(std::move(pool_[sequence_.size()]));
    sequence_.back() = sample;
    return true;
  }
  /// Empties the sequence, its elements back to the pool.
  void clear() {
    for (std::size_t i = 0; i < sequence_.size(); ++i) pool_[i] = std::move(sequence_[i]);
    sequence_.clear();
  }

 private:
  std::vector<T>& sequence_;
  std::vector<T> pool_;
};

}  // namespace passid::dds
