// ZMP preview control (Kajita 2003): Riccati gains and the CoM of a ZMP reference.
#include "passid/planning/zmp_preview.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace passid::planning {
namespace {

void requirePositive(double x, const char* name) {
  if (!(std::isfinite(x) && x > 0.0))
    throw std::invalid_argument(std::string("ZMP preview: ") + name + " = " + std::to_string(x) +
                                " must be finite and > 0");
}

}  // namespace

ZmpPreview::ZmpPreview(const PreviewSettings& s) : settings_(s) {
  requirePositive(s.dt, "dt");
  requirePositive(s.horizon, "horizon");
  requirePositive(s.com_height, "com_height");
  requirePositive(s.gravity, "gravity");
  requirePositive(s.q_zmp, "q_zmp");
  requirePositive(s.r_jerk, "r_jerk");
  const double T = s.dt;
  A_ << 1.0, T, 0.5 * T * T, 0.0, 1.0, T, 0.0, 0.0, 1.0;
  B_ << T * T * T / 6.0, 0.5 * T * T, T;
  C_ << 1.0, 0.0, -s.com_height / s.gravity;
  // P = A'PA - A'PB (R + B'PB)^-1 B'PA + C'QC, by fixed-point iteration (converges: (A, B)
  // controllable, (A, C) observable).
  const Eigen::Matrix3d Qx = s.q_zmp * C_.transpose() * C_;
  Eigen::Matrix3d P = Qx;
  for (int it = 0; it < 100000; ++it) {
    const double g = s.r_jerk + B_.dot(P * B_);
    const Eigen::RowVector3d BtPA = B_.transpose() * P * A_;
    const Eigen::Matrix3d next = A_.transpose() * P * A_ - BtPA.transpose() * BtPA / g + Qx;
    const double change = (next - P).cwiseAbs().maxCoeff();
    P = next;
    if (change <= 1e-12 * std::max(1.0, P.cwiseAbs().maxCoeff())) break;
  }
  const double g = s.r_jerk + B_.dot(P * B_);
  K_ = B_.transpose() * P * A_ / g;
  // f_j = (R + B'PB)^-1 B' (A - BK)'^(j-1) C' Q
  const int N = std::max(1, static_cast<int>(std::lround(s.horizon / s.dt)));
  f_.resize(N);
  const Eigen::Matrix3d Ac = A_ - B_ * K_;
  Eigen::Vector3d X = C_.transpose() * s.q_zmp;
  for (int j = 0; j < N; ++j) {
    f_[j] = B_.dot(X) / g;
    X = Ac.transpose() * X;
  }
}

CartTrajectory ZmpPreview::run(const std::vector<Eigen::Vector2d>& ref,
                               const Eigen::Vector2d& com0) const {
  CartTrajectory out;
  const std::size_t n = ref.size();
  out.pos.resize(n);
  out.vel.resize(n);
  out.acc.resize(n);
  out.zmp.resize(n);
  if (n == 0) return out;
  const int N = static_cast<int>(f_.size());
  Eigen::Matrix<double, 3, 2> x = Eigen::Matrix<double, 3, 2>::Zero();  // columns: x and y axes
  x.row(0) = com0.transpose();
  for (std::size_t k = 0; k < n; ++k) {
    out.pos[k] = x.row(0).transpose();
    out.vel[k] = x.row(1).transpose();
    out.acc[k] = x.row(2).transpose();
    out.zmp[k] = (C_ * x).transpose();
    Eigen::RowVector2d preview = Eigen::RowVector2d::Zero();
    for (int j = 1; j <= N; ++j) {
      const std::size_t i = std::min(n - 1, k + static_cast<std::size_t>(j));
      preview += f_[j - 1] * ref[i].transpose();
    }
    const Eigen::RowVector2d u = -K_ * x + preview;
    x = A_ * x + B_ * u;
  }
  return out;
}

}  // namespace passid::planning
