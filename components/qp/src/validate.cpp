// Input checks of a QP: sizes, NaN/Inf, bound ordering.
#include "passid/qp/validate.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace passid::qp {
namespace {

bool boundsWellFormed(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    if (std::isnan(lo[i]) || std::isnan(hi[i])) return false;
    if (lo[i] == kInf || hi[i] == -kInf) return false;
  }
  return true;
}

// Vectorisable finiteness test on the bits: an exponent field of all ones (NaN, +-Inf) turns
// the top bit on once 2^52 is added to the masked exponent; OR-ing is order independent.
bool finite(const double* data, Eigen::Index size) {
  constexpr std::uint64_t kExp = 0x7FF0000000000000ULL, kOne = 0x0010000000000000ULL;
  std::uint64_t acc = 0;
  for (Eigen::Index i = 0; i < size; ++i)
    acc |= (std::bit_cast<std::uint64_t>(data[i]) & kExp) + kOne;
  return (acc >> 63) == 0;
}

template <class M>
bool finite(const M& m) {
  return finite(m.data(), m.size());
}

bool boundsOrdered(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  for (Eigen::Index i = 0; i < lo.size(); ++i)
    if (lo[i] > hi[i]) return false;
  return true;
}

}  // namespace

Status validate(const Problem& p) {
  const Eigen::Index n = p.H.rows();
  if (n <= 0 || p.H.cols() != n || p.g.size() != n) return Status::BadInput;
  if (p.A.rows() > 0 && p.A.cols() != n) return Status::BadInput;
  if (p.b.size() != p.A.rows()) return Status::BadInput;
  if (p.C.rows() > 0 && p.C.cols() != n) return Status::BadInput;
  if (p.l.size() != p.C.rows() || p.u.size() != p.C.rows()) return Status::BadInput;
  if (p.hasBounds() && (p.x_lo.size() != n || p.x_hi.size() != n)) return Status::BadInput;
  if (!finite(p.H) || !finite(p.g) || !finite(p.A) || !finite(p.b) || !finite(p.C))
    return Status::BadInput;
  if (!boundsWellFormed(p.l, p.u) || !boundsWellFormed(p.x_lo, p.x_hi)) return Status::BadInput;
  if (!boundsOrdered(p.l, p.u) || !boundsOrdered(p.x_lo, p.x_hi)) return Status::Infeasible;
  return Status::Optimal;
}

}  // namespace passid::qp
