// Valve logic of the energy tank (eq. 28-30) with smoothstep transitions, and its integration.
#include "passid/wbc/energy_tank.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "passid/wbc/smoothstep.hpp"

namespace passid::wbc {

std::string TankParameters::validate() const {
  const std::pair<const char*, double> fields[] = {{"e_max", e_max},
                                                   {"e_min", e_min},
                                                   {"p_low", p_low},
                                                   {"e_init", e_init},
                                                   {"energy_band", energy_band},
                                                   {"power_band", power_band},
                                                   {"reserve", reserve},
                                                   {"valve_reopen_time", valve_reopen_time}};
  for (const auto& [field, value] : fields)
    if (!std::isfinite(value))
      return std::string("tank.") + field + " = " + std::to_string(value) + " must be finite";
  if (!(e_min > 0.0)) return "tank.e_min = " + std::to_string(e_min) + " must be > 0";
  if (!(e_max > e_min))
    return "tank.e_max = " + std::to_string(e_max) + " must be > e_min = " + std::to_string(e_min);
  if (!(p_low <= 0.0)) return "tank.p_low = " + std::to_string(p_low) + " must be <= 0";
  if (!(e_init >= e_min && e_init <= e_max))
    return "tank.e_init = " + std::to_string(e_init) + " must be in [e_min, e_max]";
  if (!(energy_band > 0.0))
    return "tank.energy_band = " + std::to_string(energy_band) + " must be > 0";
  if (!(power_band > 0.0))
    return "tank.power_band = " + std::to_string(power_band) + " must be > 0";
  if (!(valve_reopen_time >= 0.0 && valve_reopen_time <= 60.0))
    return "tank.valve_reopen_time = " + std::to_string(valve_reopen_time) +
           " must be in [0, 60] s";
  if (!(reserve >= 0.0 && reserve < e_max - e_min))
    return "tank.reserve = " + std::to_string(reserve) + " must be in [0, e_max - e_min)";
  return {};
}

EnergyTank::EnergyTank(const TankParameters& p) : p_(p), energy_(p.e_init) {}

double EnergyTank::powerThreshold(double b_reference) const {
  if (p_.power_limit == PowerLimit::Constant || !std::isfinite(b_reference)) return p_.p_low;
  return p_.p_low + std::min(0.0, b_reference);
}

TankCoefficients EnergyTank::coefficients(double b_sigma, double b_phi, double p_low) const {
  TankCoefficients c;
  // eq. 28: limit the power drawn from the tank to P_low (continuous at B_sigma = P_low).
  c.gamma = (b_sigma < p_low && p_low <= 0.0) ? p_low / b_sigma : 1.0;
  // eq. 29: close the outflow when the tank is empty and the net flow drains it.
  const double empty = 1.0 - smoothstep((energy_ - p_.e_min) / p_.energy_band);
  const double draining = smoothstep(-(c.gamma * b_sigma - b_phi) / p_.power_band);
  c.beta = 1.0 - empty * draining;
  // eq. 30: discard the inflow when the tank is full and the net flow fills it.
  const double full = smoothstep((energy_ - (p_.e_max - p_.energy_band)) / p_.energy_band);
  const double filling = smoothstep((c.beta * c.gamma * b_sigma - b_phi) / p_.power_band);
  c.alpha = full * filling;
  return c;
}

TankCoefficients EnergyTank::limitReopening(const TankCoefficients& c, const TankCoefficients& prev,
                                            double dt) const {
  if (!(p_.valve_reopen_time > 0.0)) return c;
  const double step = dt / p_.valve_reopen_time;
  TankCoefficients out = c;
  out.gamma = std::min(c.gamma, prev.gamma + step);
  out.beta = std::min(c.beta, prev.beta + step);
  out.alpha = std::clamp(c.alpha, prev.alpha - step, prev.alpha + step);
  return out;
}

double EnergyTank::admissibleRate(double rate, double dt, double offset, double spare,
                                  double unforced) const {
  const double floor = std::min(energy_, p_.e_min + spare);
  const double ceiling = std::max(energy_, p_.e_max);
  const double hi = (ceiling - energy_ - offset) / dt;
  const double forced = std::max(0.0, (floor - energy_ - (offset - unforced)) / dt);
  const double lo = std::min({(floor - energy_ - offset) / dt, forced, hi});
  return std::clamp(rate, lo, hi);
}

}  // namespace passid::wbc
