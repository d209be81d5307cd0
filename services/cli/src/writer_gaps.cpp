// WriterGaps: the per-writer numbering the recorder's loss counts come from.
#include "passid/cli/writer_gaps.hpp"

#include <algorithm>

namespace passid::cli {

std::uint64_t WriterGaps::arrived(const eprosima::fastrtps::rtps::GUID_t& writer,
                                  std::uint64_t first, std::size_t count, bool last,
                                  std::uint64_t last_seq) {
  for (Stream& w : writers_) {
    if (!w.used) w = Stream{writer, 0, true};
    if (w.guid != writer) continue;
    const std::uint64_t lost = first > w.next ? first - w.next : 0;
    w.next = std::max(w.next, first + count);
    w.ended = last;
    if (count > 0) w.any = true, w.last_seq = last_seq;
    return lost;
  }
  return 0;
}

std::vector<std::uint64_t> WriterGaps::unfinishedEnds() const {
  std::vector<std::uint64_t> ends;
  for (const Stream& w : writers_)
    if (w.used && !w.ended && w.any) ends.push_back(w.last_seq);
  return ends;
}

}  // namespace passid::cli
