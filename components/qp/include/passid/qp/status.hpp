// Outcome codes of a QP solve and their printable names.
#pragma once

namespace passid::qp {

enum class Status {
  Optimal,         // KKT point found within tolerances
  Infeasible,      // constraints (or equalities) cannot all be satisfied
  IterationLimit,  // Settings::max_iterations reached; Result holds the last dual-feasible iterate
  TimeLimit,       // Settings::time_limit_s exceeded; Result holds the last dual-feasible iterate
  NotConvex,       // reduced Hessian not positive definite (after the optional regularisation)
  BadInput,        // NaN/Inf in the data, mismatched sizes, l > u bounds given as +inf/-inf
};

const char* to_string(Status status);

}  // namespace passid::qp
