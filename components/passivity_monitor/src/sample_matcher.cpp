// SampleMatcher: the ring is allocated here, once.
#include "passid/passivity_monitor/sample_matcher.hpp"

#include <stdexcept>
#include <string>

namespace passid::passivity_monitor {

SampleMatcher::SampleMatcher(int capacity) {
  if (capacity < 2 || capacity > 65536)
    throw std::invalid_argument("SampleMatcher: capacity " + std::to_string(capacity) +
                                " outside [2, 65536]");
  slots_.resize(static_cast<std::size_t>(capacity));
}

}  // namespace passid::passivity_monitor
