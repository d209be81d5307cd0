// The global energy tank (Sec. V-B, eq. 27-30): valves alpha, beta, gamma and its integration.
#pragma once

#include <string>

namespace passid::wbc {

/// What gamma's power threshold is (README.md, "Valves"): the paper's constant P_low, or P_low
/// added to the power the task references draw by themselves (ref. [12]: a threshold that
/// follows the task's progression).
enum class PowerLimit { Constant, Reference };

/// Design values of the tank (the paper's: E_max 5 J, E_min 0.1 J, P_low -1 W).
struct TankParameters {
  double e_max = 5.0;   ///< J
  double e_min = 0.1;   ///< J
  double p_low = -1.0;  ///< W, <= 0
  double e_init = 3.0;  ///< J
  /// Width of the smooth valve transitions: beta opens over [E_min, E_min + energy_band] and
  /// alpha closes over [E_max - energy_band, E_max]; both over power_band of net flow.
  double energy_band = 0.1;  ///< J
  double power_band = 0.1;   ///< W
  /// Energy above E_min the QP may not spend: it pays the difference between what a torque
  /// really delivers over the plant's step and what the ledger counted for it (README.md,
  /// "Port energy"), so that E_tank stays >= E_min.
  double reserve = 0.15;  ///< J
  /// Valve dynamics (README.md, "Valves"): gamma and beta close at once but reopen no faster
  /// than from 0 to 1 in this time; alpha moves no faster either way. 0: the paper's valves,
  /// which follow eq. 28-30 at every cycle.
  double valve_reopen_time = 0.5;  ///< s
  /// Constant: gamma limits B_sigma to P_low (eq. 28). Reference: to P_low + min(0, B_ref), B_ref
  /// being the power the tasks' references draw when tracked exactly (README.md, "Valves").
  PowerLimit power_limit = PowerLimit::Constant;

  /// Why the parameters are unusable ("" when fine); names the field and value.
  std::string validate() const;
};

/// The valve coefficients of one cycle.
struct TankCoefficients {
  double alpha = 0.0;  ///< overflow valve (1: tank full, inflow discarded), eq. 30
  double beta = 1.0;   ///< outflow valve (0: tank empty, tasks cut), eq. 29
  double gamma = 1.0;  ///< power-flow limiter P_low / B_sigma, eq. 28
};

/// E_tank = s^2 / 2 with the valves of eq. 27-30, smoothed by quintic smoothsteps.
class EnergyTank {
 public:
  explicit EnergyTank(const TankParameters& p = {});

  const TankParameters& parameters() const { return p_; }
  /// Changes E_max, E_min, P_low (validated by the caller); keeps the stored energy.
  void setParameters(const TankParameters& p) { p_ = p; }
  double energy() const { return energy_; }
  void reset() { energy_ = p_.e_init; }
  void setEnergy(double e) { energy_ = e; }

  /// The threshold of eq. 28 this cycle: P_low, plus min(0, b_reference) with
  /// PowerLimit::Reference (b_reference: the references' own power, W).
  double powerThreshold(double b_reference) const;
  /// gamma (eq. 28) against the threshold `p_low` (powerThreshold), beta (eq. 29), alpha (eq. 30)
  /// for the controllable flow B_sigma and the uncontrollable one B_phi (both in W), with
  /// smooth transitions.
  TankCoefficients coefficients(double b_sigma, double b_phi, double p_low) const;
  /// With the configured constant P_low.
  TankCoefficients coefficients(double b_sigma, double b_phi) const {
    return coefficients(b_sigma, b_phi, p_.p_low);
  }
  /// The valve dynamics applied to this cycle's coefficients `c` given the last cycle's `prev`,
  /// over dt: gamma and beta no higher than prev + dt / valve_reopen_time, alpha within that
  /// rate of prev. Closing a valve is always allowed at once (less energy to the robot).
  TankCoefficients limitReopening(const TankCoefficients& c, const TankCoefficients& prev,
                                  double dt) const;
  /// dE/dt = (1 - alpha)(beta gamma B_sigma - B_phi) (eq. 25-27 with E = s^2/2).
  static double rate(const TankCoefficients& c, double b_sigma, double b_phi) {
    return (1.0 - c.alpha) * (c.beta * c.gamma * b_sigma - b_phi);
  }
  /// The rate actually applied over dt: rate() limited so that E + offset + rate dt stays in
  /// [E_min + spare, E_max] (or does not leave further if it started outside), `spare` being
  /// the reserve kept back. `offset` is energy the tank pays or receives this cycle outside the
  /// rate (the storage and port corrections, README.md); of it, `unforced` may not make the
  /// lower limit positive: a debt the tank cannot pay does not ask the robot for energy (that
  /// demand, met within one step, is what makes a sampled controller chatter). What the tank
  /// cannot pay is what the passivity constraint then forbids the QP to spend.
  double admissibleRate(double rate, double dt, double offset = 0.0, double spare = 0.0,
                        double unforced = 0.0) const;
  /// E += rate dt + offset.
  void integrate(double rate, double dt, double offset = 0.0) { energy_ += rate * dt + offset; }

 private:
  TankParameters p_;
  double energy_;
};

}  // namespace passid::wbc
