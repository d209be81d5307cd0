// Synthetic cycles for the monitor's tests: a storage that follows the port power exactly,
// minus a dissipation, plus an injection.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "passid/passivity_monitor/consistency_check.hpp"

namespace passid::passivity_monitor::testing {

/// Cycle k at t = k dt: qdot_i = sin(k dt + i), tau_i = 10 cos(2 k dt + i) on nj joints; the
/// storage follows the controller's explicit-Euler tank, H_k = H_{k-1} + dt Hdot_k with
/// Hdot_k = P_k - dissipation + injection (P = -qdot^T tau, eq. 11).
struct SyntheticRun {
  int nj = 32;
  double dt = 1e-3;
  double dissipation = 0.0;  // W drawn from the storage (passive when >= 0)
  double injection = 0.0;    // W added to the storage (non-passive when > 0)
  double drive = 0.0;        // N.m on joint 0 turning at 1 rad/s: delivers `drive` W
  double h = 3.0;
  double energy = 3.0, e_min = 0.1, e_max = 5.0;
  std::array<double, kMaxJoints> qdot{}, tau{};

  CycleInput cycle(std::uint64_t k) {
    const double t = static_cast<double>(k) * dt;
    for (int i = 0; i < nj; ++i) {
      qdot[i] = std::sin(t + i);
      tau[i] = 10.0 * std::cos(2.0 * t + i);
    }
    if (drive != 0.0) qdot[0] = 1.0, tau[0] = drive;
    const double p = portPower(nj, qdot.data(), tau.data());
    const double hdot = p - dissipation + injection;
    if (k > 0) h += dt * hdot;
    CycleInput in;
    in.seq = k;
    in.t = t;
    in.nj = nj;
    in.qdot = qdot.data();
    in.tau = tau.data();
    in.tank = TankSample{h, energy, e_min, e_max, hdot, p};
    return in;
  }
};

}  // namespace passid::passivity_monitor::testing
