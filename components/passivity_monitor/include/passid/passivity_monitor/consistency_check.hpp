// ConsistencyCheck: the controller's self-reported passivity rate (eq. 34) and tank bounds,
// per matched cycle. Not the proof of passivity (see IndependentCheck): a check of the
// controller's own figures against the torque it sent.
#pragma once

#include <cstdint>

namespace passid::passivity_monitor {

inline constexpr int kMaxJoints = 64;  // MAX_JOINTS of idl/Common.idl

/// Slack of each check (components/passivity_monitor/README.md says why these defaults).
struct Tolerances {
  double rate = 1e-6;         ///< W: Hdot <= -qdot^T tau + rate (eq. 34), consistency
  double independent = 1e-3;  ///< J: W(t) <= H(0) - E_min + independent (eq. 9, 11)
  double tank = 1e-9;         ///< J: E_min - tank <= E_tank <= E_max + tank
};

/// The TankState fields the consistency check uses (the controller's own figures).
struct TankSample {
  double h = 0.0;           ///< H after the cycle [J]
  double energy = 0.0;      ///< E_tank after the cycle [J]
  double e_min = 0.0;       ///< [J]
  double e_max = 0.0;       ///< [J]
  double h_dot = 0.0;       ///< Hdot = beta gamma Sdot + dE [W] (eq. 33)
  double port_power = 0.0;  ///< the controller's -v^T N^T tau [W]
};

/// One matched cycle: the state's joint rates, the torque answering it, the tank after it.
struct CycleInput {
  std::uint64_t seq = 0;
  double t = 0.0;                ///< sim time of the state [s]
  int nj = 0;                    ///< joints in qdot and tau
  const double* qdot = nullptr;  ///< RobotState.v [rad/s]
  const double* tau = nullptr;   ///< JointCommand.tau [N.m]
  TankSample tank;
};

/// What one cycle showed.
struct CycleResult {
  std::uint64_t seq = 0;
  double t = 0.0;
  double port_power = 0.0;   ///< -qdot^T tau, recomputed [W]
  double storage = 0.0;      ///< the controller's H [J]
  double rate_excess = 0.0;  ///< Hdot - port_power [W]
  double tank_energy = 0.0;
  bool tank_in_bounds = true;
  bool rate_violated = false;
  bool non_finite = false;  ///< a NaN/inf input: counted as a violation
  bool violated() const { return rate_violated || non_finite; }
  bool anyViolation() const { return violated() || !tank_in_bounds; }
};

/// Totals over the run (the summary).
struct Totals {
  std::uint64_t samples = 0;
  std::uint64_t violations = 0;       ///< cycles with the rate violated or a non-finite input
  std::uint64_t rate_violations = 0;  ///< of which the rate check (eq. 34)
  std::uint64_t tank_violations = 0;  ///< cycles with E_tank out of [E_min, E_max]
  double worst_rate_excess = 0.0;     ///< max of Hdot - port_power [W]
  double worst_port_mismatch = 0.0;   ///< max |TankState.port_power - recomputed| [W]
};

/// Fed once per matched cycle, in seq order: P = -qdot^T tau of the port {-Nv, tau} (eq. 11;
/// N^T tau has the joint torques on the joint rows only), Hdot <= P + tolerance (eq. 34), and
/// the tank within its bounds. Never allocates.
class ConsistencyCheck {
 public:
  explicit ConsistencyCheck(const Tolerances& tolerances = {}) : tol_(tolerances) {}

  void setTolerances(const Tolerances& tolerances) { tol_ = tolerances; }
  const Tolerances& tolerances() const { return tol_; }

  const CycleResult& feed(const CycleInput& in);
  const CycleResult& last() const { return last_; }
  const Totals& totals() const { return totals_; }
  void reset() { *this = ConsistencyCheck(tol_); }

 private:
  Tolerances tol_;
  CycleResult last_;
  Totals totals_;
  bool have_worst_ = false;
};

/// -qdot^T tau over nj joints [W] (eq. 11).
double portPower(int nj, const double* qdot, const double* tau);

}  // namespace passid::passivity_monitor
