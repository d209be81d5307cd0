// Input checks of a QP: sizes, NaN/Inf, bound ordering; run before any factorisation.
#pragma once

#include "passid/qp/problem.hpp"

namespace passid::qp {

// Status::Optimal when the problem is well formed, Status::BadInput for mismatched sizes,
// NaN/Inf in H, g, A, b, C, NaN in bounds or a bound of +inf below / -inf above, and
// Status::Infeasible when some l_i > u_i or x_lo_j > x_hi_j. Never allocates.
Status validate(const Problem& problem);

}  // namespace passid::qp
