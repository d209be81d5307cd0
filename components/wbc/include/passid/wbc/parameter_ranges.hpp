// The ranges of the controller's tunable numbers: one table for the controller file's reader and
// the runtime parameters, so a value a file may hold is a value the parameter service accepts.
#pragma once

namespace passid::wbc {

/// A closed interval [lo, hi].
struct Range {
  double lo, hi;
};

namespace ranges {
inline constexpr Range kGain{0.0, 1e5};            ///< Kp (1/s^2), Kd (1/s), force-task kp/ki
inline constexpr Range kWeight{0.0, 1e6};          ///< a task's or a contact's QP weight
inline constexpr Range kTankEnergy{0.0, 1e4};      ///< tank.e_max, e_min, e_init, reserve (J)
inline constexpr Range kTankPower{-1e4, 0.0};      ///< tank.p_low (W)
inline constexpr Range kTankBand{0.0, 1e4};        ///< tank.energy_band (J), power_band (W)
inline constexpr Range kRampTime{0.0, 60.0};       ///< gains.ramp_time, tank.valve_reopen_time (s)
inline constexpr Range kRampMargin{0.0, 1e4};      ///< gains.ramp_margin (J)
inline constexpr Range kForce{0.0, 1e5};           ///< contact normal-force bounds, windup (N)
inline constexpr Range kFriction{0.0, 10.0};       ///< a contact's friction coefficient mu
inline constexpr Range kRegularisation{0.0, 1e3};  ///< QP regularisations, damping gains
}  // namespace ranges

}  // namespace passid::wbc
