// PassivityBalance: the monitor's independent check of the storage balance (eq. 9-11, 34).
#pragma once

#include <cstdint>

namespace passid::passivity_monitor {

inline constexpr int kMaxJoints = 64;  // MAX_JOINTS of idl/Common.idl

/// Slack of each check (components/passivity_monitor/README.md says why these defaults).
struct Tolerances {
  double rate = 1e-6;    ///< W: Hdot <= -qdot^T tau + rate (eq. 34)
  double energy = 1e-2;  ///< J: H(t) - H(t0) <= integral of -qdot^T tau + energy (eq. 9, 11)
  double tank = 1e-9;    ///< J: E_min - tank <= E_tank <= E_max + tank
};

/// The TankState fields the checks use (the controller's own figures).
struct TankSample {
  double h = 0.0;           ///< H = S + E_tank after the cycle [J]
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
  double port_power = 0.0;       ///< -qdot^T tau, recomputed [W]
  double port_energy = 0.0;      ///< integral of port_power since the first cycle [J]
  double storage = 0.0;          ///< H [J]
  double storage_initial = 0.0;  ///< H of the first cycle [J]
  double balance = 0.0;          ///< H - H0 - port_energy [J]
  double margin = 0.0;           ///< energy tolerance - balance [J]
  double rate_excess = 0.0;      ///< Hdot - port_power [W]
  double tank_energy = 0.0;
  bool tank_in_bounds = true;
  bool balance_violated = false;
  bool rate_violated = false;
  bool non_finite = false;  ///< a NaN/inf input: counted as a violation
  bool violated() const { return balance_violated || rate_violated || non_finite; }
  bool anyViolation() const { return violated() || !tank_in_bounds; }
};

/// Totals over the run (the summary).
struct Totals {
  std::uint64_t samples = 0;
  std::uint64_t violations = 0;       ///< cycles with the balance, rate or finiteness violated
  std::uint64_t rate_violations = 0;  ///< of which the rate check (eq. 34)
  std::uint64_t tank_violations = 0;  ///< cycles with E_tank out of [E_min, E_max]
  double worst_balance = 0.0;         ///< max of balance [J]
  double worst_rate_excess = 0.0;     ///< max of Hdot - port_power [W]
  double worst_port_mismatch = 0.0;   ///< max |TankState.port_power - recomputed| [W]
  double port_energy = 0.0;
  double final_balance = 0.0;
};

/// Fed once per matched cycle, in seq order. The port power of the controller's port
/// {-Nv, tau} is P = -qdot^T tau (eq. 11; N^T tau has the joint torques on the joint rows
/// only). It is integrated by the rectangle rule with each cycle's own power over the
/// interval since the previous cycle, P_k (t_k - t_{k-1}): the controller integrates its tank
/// explicitly, E_{k+1} = E_k + dt dE_k with cycle k's rate, and publishes H_k = S_k + E_{k+1},
/// so the tank part of H_k - H_0 is exactly dt sum_{j=1..k} dE_j, which eq. 34 bounds term by
/// term by dt sum_{j=1..k} P_j. The first cycle only sets H0. Never allocates.
class PassivityBalance {
 public:
  explicit PassivityBalance(const Tolerances& tolerances = {}) : tol_(tolerances) {}

  void setTolerances(const Tolerances& tolerances) { tol_ = tolerances; }
  const Tolerances& tolerances() const { return tol_; }

  const CycleResult& feed(const CycleInput& in);
  const CycleResult& last() const { return last_; }
  const Totals& totals() const { return totals_; }
  void reset();

 private:
  Tolerances tol_;
  CycleResult last_;
  Totals totals_;
  bool started_ = false;
  bool have_worst_ = false;
  double t_prev_ = 0.0;
};

/// -qdot^T tau over nj joints [W] (eq. 11).
double portPower(int nj, const double* qdot, const double* tau);

}  // namespace passid::passivity_monitor
