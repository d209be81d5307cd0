// PassivityBalance: eq. 9-11 integrated, eq. 34 per cycle, the tank bounds.
#include "passid/passivity_monitor/passivity_balance.hpp"

#include <algorithm>
#include <cmath>

namespace passid::passivity_monitor {

double portPower(int nj, const double* qdot, const double* tau) {
  double p = 0.0;
  for (int i = 0; i < nj; ++i) p -= qdot[i] * tau[i];
  return p;
}

void PassivityBalance::reset() {
  last_ = CycleResult{};
  totals_ = Totals{};
  started_ = false;
  have_worst_ = false;
  t_prev_ = 0.0;
}

const CycleResult& PassivityBalance::feed(const CycleInput& in) {
  CycleResult& r = last_;
  const TankSample& k = in.tank;
  r.seq = in.seq;
  r.t = in.t;
  r.port_power = portPower(in.nj, in.qdot, in.tau);
  r.non_finite = !std::isfinite(r.port_power) || !std::isfinite(k.h) || !std::isfinite(k.h_dot) ||
                 !std::isfinite(k.energy) || !std::isfinite(in.t);
  if (!started_) {
    if (r.non_finite) {  // no baseline from a NaN: count it, wait for a finite cycle
      ++totals_.samples;
      ++totals_.violations;
      return r;
    }
    // The first cycle sets H(t0); its own power went into H0 already (E_1 = E_0 + dt dE_0).
    started_ = true;
    r.storage_initial = k.h;
    r.port_energy = 0.0;
  } else if (!r.non_finite) {
    const double dt = std::max(0.0, in.t - t_prev_);
    r.port_energy += r.port_power * dt;  // rectangle, cycle k's power over (t_{k-1}, t_k]
  }
  if (std::isfinite(in.t)) t_prev_ = in.t;
  r.storage = k.h;
  r.balance = (k.h - r.storage_initial) - r.port_energy;  // eq. 9 / 11: <= 0 when passive
  r.margin = tol_.energy - r.balance;
  r.rate_excess = k.h_dot - r.port_power;  // eq. 34: <= 0 when passive
  r.tank_energy = k.energy;
  r.balance_violated = r.balance > tol_.energy;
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
    s.worst_balance = first ? r.balance : std::max(s.worst_balance, r.balance);
    s.worst_rate_excess = first ? r.rate_excess : std::max(s.worst_rate_excess, r.rate_excess);
    s.worst_port_mismatch = std::max(s.worst_port_mismatch, std::abs(k.port_power - r.port_power));
  }
  s.port_energy = r.port_energy;
  s.final_balance = r.balance;
  return r;
}

}  // namespace passid::passivity_monitor
