// The monitor's end-of-run summary: one line for stdout, a JSON file for scripts.
#pragma once

#include <cstdint>
#include <string>

#include "passid/passivity_monitor/consistency_check.hpp"
#include "passid/passivity_monitor/independent_check.hpp"

namespace passid::passivity_monitor {

struct Summary {
  Totals totals;  ///< the consistency check
  IndependentTotals independent;
  Tolerances tolerances;
  std::uint64_t missing_samples = 0;      ///< seqs in the observed range that found no partner
  std::uint64_t invalid_samples = 0;      ///< matched, but nj out of range or state/command differ
  std::uint64_t stale_samples = 0;        ///< parts older than the cycles already checked
  std::uint64_t implausible_samples = 0;  ///< refused: a seq far ahead of its stream (SeqGate)
  std::uint64_t pending_at_end = 0;       ///< incomplete cycles after the last complete one
};

std::string summaryLine(const Summary& s);
/// {independent_violations, independent_margin_min, independent_work, unchecked_time,
/// unchecked_intervals, consistency_violations, ...} (README.md); throws std::runtime_error
/// naming the file on failure.
void writeSummaryJson(const std::string& file, const Summary& s);

}  // namespace passid::passivity_monitor
