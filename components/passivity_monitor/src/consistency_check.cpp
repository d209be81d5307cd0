// ConsistencyCheck: eq. 34 per cycle from the controller's Hdot and the torque it sent, and the
// tank bounds.
#include "passid/passivity_monitor/consistency_check.hpp"

#include <algorithm>
#include <cmath>

namespace passid::passivity_monitor {

double portPower(int nj, const double* qdot, const double* tau) {
  double p = 0.0;
  for (int i = 0; i < nj; ++i) p -= qdot[i] * tau[i];
  return p;
}

const CycleResult& ConsistencyCheck::feed(const CycleInput& in) {
  CycleResult& r = last_;
  const TankSample& k = in.tank;
  r.seq = in.seq;
  r.t = in.t;
  r.port_power = portPower(in.nj, in.qdot, in.tau);
  r.non_finite = !std::isfinite(r.port_power) || !std::isfinite(k.h) || !std::isfinite(k.h_dot) ||
                 !std::isfinite(k.energy) || !std::isfinite(in.t);
  r.storage = k.h;
  r.rate_excess = k.h_dot - r.port_power;  // eq. 34: <= 0 when passive
  r.tank_energy = k.energy;
  r.rate_violated = r.rate_excess > tol_.rate;
  r.tank_in_bounds = k.energy >= k.e_min - tol_.tank && k.energy <= k.e_max + tol_.tank;

  Totals& s = totals_;
  ++s.samples;
  if (r.violated()) ++s.violations;
  if (r.rate_violated) ++s.rate_violations;
  if (!r.tank_in_bounds) ++s.tank_violations;
  if (!r.non_finite) {
    const bool first = !have_worst_;
    have_worst_ = true;
    s.worst_rate_excess = first ? r.rate_excess : std::max(s.worst_rate_excess, r.rate_excess);
    s.worst_port_mismatch = std::max(s.worst_port_mismatch, std::abs(k.port_power - r.port_power));
  }
  return r;
}

}  // namespace passid::passivity_monitor
