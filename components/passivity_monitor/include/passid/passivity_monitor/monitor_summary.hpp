// The monitor's end-of-run summary: one line for stdout, a JSON file for scripts.
#pragma once

#include <cstdint>
#include <string>

#include "passid/passivity_monitor/passivity_balance.hpp"

namespace passid::passivity_monitor {

struct Summary {
  Totals totals;
  Tolerances tolerances;
  std::uint64_t missing_samples = 0;  ///< seqs in the observed range that found no partner
  std::uint64_t invalid_samples = 0;  ///< matched, but nj out of range or state/command differ
  std::uint64_t stale_samples = 0;    ///< parts older than the cycles already checked
  std::uint64_t pending_at_end = 0;   ///< incomplete cycles after the last complete one
};

std::string summaryLine(const Summary& s);
/// {samples, missing_samples, violations, tank_violations, worst_balance, worst_rate_excess,
/// port_energy, final_balance, ...}; throws std::runtime_error naming the file on failure.
void writeSummaryJson(const std::string& file, const Summary& s);

}  // namespace passid::passivity_monitor
