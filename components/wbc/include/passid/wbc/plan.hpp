// A plan the controller executes: its reference timeline and, when the planner designed it, the
// tank it needs.
#pragma once

#include <optional>

#include "passid/wbc/reference_timeline.hpp"

namespace passid::wbc {

/// The tank a planner designed for its references (a walk's, planning/tank_design.hpp). E_min
/// and the valve bands stay the controller's own.
struct TankBudget {
  double e_max = 0.0;   ///< J
  double e_init = 0.0;  ///< J, the energy a controller built for the plan starts with
  double p_low = 0.0;   ///< W, <= 0
};

/// What the planner sends and the controller adopts between two cycles. Without a tank budget
/// the controller keeps the tank it was configured with (the stated default).
struct Plan {
  ReferenceTimeline timeline;
  std::optional<TankBudget> tank;
  unsigned id = 0;  ///< the planner's number (0: not numbered)
};

}  // namespace passid::wbc
