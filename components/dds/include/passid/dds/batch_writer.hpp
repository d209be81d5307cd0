// The writer of a batch topic (idl/Batches.idl): numbers what it sends and marks its clean end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"

namespace passid::dds {

/// A Writer of RobotStateBatch or ControllerBatch on the telemetry_batch profile that owns the
/// batch message: the loop fills its sequences (BatchSlots), send() numbers and writes it.
template <class PST>
class BatchWriter : public Writer<PST> {
 public:
  using Batch = typename PST::type;
  BatchWriter(Participant& participant, const std::string& topic)
      : Writer<PST>(participant, topic, topics::kTelemetryBatchProfile) {}

  Batch& batch() { return batch_; }
  /// Writes the batch's `count` samples with first_index = the samples sent before; `last`: the
  /// stream's clean end (written even with no sample). False when there was nothing to write:
  /// the caller empties its sequences on true.
  bool send(std::size_t count, bool last = false) {
    if (count == 0 && !last) return false;
    batch_.first_index(sent_);
    batch_.last(last);
    this->write(batch_);  // a refused write is a gap in first_index: counted as lost
    sent_ += count;
    return true;
  }

 private:
  Batch batch_;
  std::uint64_t sent_ = 0;
};

}  // namespace passid::dds
