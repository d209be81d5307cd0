// Summary: the line and the JSON file written at shutdown.
#include "passid/passivity_monitor/monitor_summary.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace passid::passivity_monitor {

std::string summaryLine(const Summary& s) {
  const Totals& t = s.totals;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "passid-monitor: %llu samples, %llu missing, %llu violations (%llu rate), %llu "
                "tank violations, worst balance %.6g J, worst rate excess %.6g W, port energy "
                "%.6g J, final balance %.6g J",
                static_cast<unsigned long long>(t.samples),
                static_cast<unsigned long long>(s.missing_samples),
                static_cast<unsigned long long>(t.violations),
                static_cast<unsigned long long>(t.rate_violations),
                static_cast<unsigned long long>(t.tank_violations), t.worst_balance,
                t.worst_rate_excess, t.port_energy, t.final_balance);
  return buf;
}

void writeSummaryJson(const std::string& file, const Summary& s) {
  const Totals& t = s.totals;
  nlohmann::json j;
  j["samples"] = t.samples;
  j["missing_samples"] = s.missing_samples;
  j["violations"] = t.violations;
  j["tank_violations"] = t.tank_violations;
  j["worst_balance"] = t.worst_balance;
  j["worst_rate_excess"] = t.worst_rate_excess;
  j["port_energy"] = t.port_energy;
  j["final_balance"] = t.final_balance;
  j["rate_violations"] = t.rate_violations;
  j["worst_port_mismatch"] = t.worst_port_mismatch;
  j["invalid_samples"] = s.invalid_samples;
  j["stale_samples"] = s.stale_samples;
  j["pending_at_end"] = s.pending_at_end;
  j["tolerance"] = s.tolerances.rate;
  j["energy_tolerance"] = s.tolerances.energy;
  j["tank_tolerance"] = s.tolerances.tank;
  std::ofstream out(file);
  if (!out) throw std::runtime_error("summary: cannot write " + file);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("summary: writing " + file + " failed");
}

}  // namespace passid::passivity_monitor
