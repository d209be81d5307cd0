// Quintic smoothstep 6x^5 - 15x^4 + 10x^3 on [0, 1], used for smooth valve transitions.
#pragma once

#include <algorithm>

namespace passid::wbc {

/// 0 for x <= 0, 1 for x >= 1, C2-smooth in between.
inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
}

}  // namespace passid::wbc
