// Input checks of a QP: sizes, NaN/Inf, bound ordering.
#include "passid/qp/validate.hpp"

#include <cmath>

namespace passid::qp {
namespace {

bool boundsWellFormed(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    if (std::isnan(lo[i]) || std::isnan(hi[i])) return false;
    if (lo[i] == kInf || hi[i] == -kInf) return false;
  }
  return true;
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
  if (!p.H.allFinite() || !p.g.allFinite() || !p.A.allFinite() || !p.b.allFinite() ||
      !p.C.allFinite())
    return Status::BadInput;
  if (!boundsWellFormed(p.l, p.u) || !boundsWellFormed(p.x_lo, p.x_hi)) return Status::BadInput;
  if (!boundsOrdered(p.l, p.u) || !boundsOrdered(p.x_lo, p.x_hi)) return Status::Infeasible;
  return Status::Optimal;
}

}  // namespace passid::qp
