// Per writer of a recorded stream, the samples it sent that never arrived: gaps in its numbering.
#pragma once

#include <fastdds/rtps/common/Guid.h>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace passid::cli {

/// Each writer numbers what it sends from 0 (a batch's first_index; an RTPS sequence number
/// minus 1). Samples that arrive past what that writer's earlier ones covered were preceded by
/// lost ones, the difference; so were those before a writer's first arrival (the recorder
/// exists before any writer of its run). A writer's stream ended cleanly when its newest arrival
/// said so (a batch marked `last`). Up to kWriters writers; more are not tracked. One thread.
class WriterGaps {
 public:
  /// Samples [first, first + count) of `writer` arrived, the newest with seq `last_seq` (when
  /// count > 0); `last`: the writer's clean end. Returns the samples lost before them.
  std::uint64_t arrived(const eprosima::fastrtps::rtps::GUID_t& writer, std::uint64_t first,
                        std::size_t count, bool last = false, std::uint64_t last_seq = 0);
  /// The newest sample seq of each writer whose stream did not end cleanly.
  std::vector<std::uint64_t> unfinishedEnds() const;

 private:
  struct Stream {
    eprosima::fastrtps::rtps::GUID_t guid;
    std::uint64_t next = 0;  // the number of the first sample not yet covered
    bool used = false, ended = false, any = false;
    std::uint64_t last_seq = 0;
  };
  static constexpr std::size_t kWriters = 8;
  std::array<Stream, kWriters> writers_{};
};

}  // namespace passid::cli
