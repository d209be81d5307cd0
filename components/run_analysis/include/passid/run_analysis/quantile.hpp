// The p-quantile of a sample (nearest rank): step-time statistics of runs, the sim and benchmarks.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace passid::run_analysis {

/// The p-quantile (0..1, nearest rank) of x; 0 when empty.
inline double quantile(std::vector<double> x, double p) {
  if (x.empty()) return 0.0;
  const std::size_t k = std::min(x.size() - 1, static_cast<std::size_t>(p * (x.size() - 1) + 0.5));
  std::nth_element(x.begin(), x.begin() + static_cast<long>(k), x.end());
  return x[k];
}

}  // namespace passid::run_analysis
