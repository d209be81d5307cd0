// Summary: the line and the JSON file written at shutdown.
#include "passid/passivity_monitor/monitor_summary.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "passid/config/atomic_file.hpp"

namespace passid::passivity_monitor {

std::string summaryLine(const Summary& s) {
  const Totals& t = s.totals;
  const IndependentTotals& i = s.independent;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "passid-monitor: independent: %llu states checked, %llu violations, margin min "
                "%.6g J, work %.6g J, %llu unchecked (%.4g s, %llu lost); balance: %llu "
                "violations of %llu, max %.4g J; consistency: %llu "
                "cycles, %llu missing, %llu violations, %llu tank violations, worst rate excess "
                "%.6g W",
                static_cast<unsigned long long>(i.checked),
                static_cast<unsigned long long>(i.violations), i.margin_min, i.work,
                static_cast<unsigned long long>(i.unchecked), i.unchecked_time,
                static_cast<unsigned long long>(i.lost),
                static_cast<unsigned long long>(i.balance_violations),
                static_cast<unsigned long long>(i.balance_checked), i.balance_max,
                static_cast<unsigned long long>(t.samples),
                static_cast<unsigned long long>(s.missing_samples),
                static_cast<unsigned long long>(t.violations),
                static_cast<unsigned long long>(t.tank_violations), t.worst_rate_excess);
  return buf;
}

void writeSummaryJson(const std::string& file, const Summary& s) {
  const Totals& t = s.totals;
  const IndependentTotals& i = s.independent;
  nlohmann::json j;
  // the independent check (eq. 9 from the plant's states)
  j["independent_checked"] = i.checked;
  j["independent_violations"] = i.violations;
  j["independent_margin_min"] = i.checked > 0 ? nlohmann::json(i.margin_min) : nullptr;
  j["independent_work"] = i.work;
  j["independent_declared"] = i.declared;
  j["balance_checked"] = i.balance_checked;
  j["balance_violations"] = i.balance_violations;
  j["balance_max"] = i.balance_checked > 0 ? nlohmann::json(i.balance_max) : nullptr;
  j["storage_floor_min"] = i.balance_checked > 0 ? nlohmann::json(i.storage_floor_min) : nullptr;
  j["independent_anchors"] = i.anchors;
  j["unchecked_states"] = i.unchecked;
  j["lost_states"] = i.lost;
  j["stale_states"] = i.stale;
  j["unchecked_time"] = i.unchecked_time;
  j["unchecked_interval_count"] = i.interval_count;
  nlohmann::json intervals = nlohmann::json::array();
  for (const auto& [from, to] : i.intervals) intervals.push_back({from, to});
  j["unchecked_intervals"] = intervals;
  // the consistency check (eq. 34 from the controller's own figures)
  j["consistency_samples"] = t.samples;
  j["consistency_violations"] = t.violations;
  j["rate_violations"] = t.rate_violations;
  j["tank_violations"] = t.tank_violations;
  j["worst_rate_excess"] = t.worst_rate_excess;
  j["worst_port_mismatch"] = t.worst_port_mismatch;
  j["missing_samples"] = s.missing_samples;
  j["invalid_samples"] = s.invalid_samples;
  j["stale_samples"] = s.stale_samples;
  j["implausible_samples"] = s.implausible_samples;
  j["pending_at_end"] = s.pending_at_end;
  j["tolerance"] = s.tolerances.rate;
  j["independent_tolerance"] = s.tolerances.independent;
  j["tank_tolerance"] = s.tolerances.tank;
  config::writeFileAtomically(file, j.dump(2) + "\n");  // whole or not at all
}

}  // namespace passid::passivity_monitor
