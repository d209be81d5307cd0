// exp/log on SE(3) (closed form with small-angle series) and the configuration operations.
#include "passid/dynamics/configuration.hpp"

#include <cmath>

namespace passid::dynamics {
namespace {

/// Coefficients of V = I + b [w]x + c [w]x^2 for the SO(3) angle theta (series near 0).
void leftJacobianCoefficients(double theta, double& a, double& b, double& c) {
  const double t2 = theta * theta;
  if (theta < 1e-4) {
    a = 1.0 - t2 / 6.0;          // sin(t)/t
    b = 0.5 - t2 / 24.0;         // (1 - cos t)/t^2
    c = 1.0 / 6.0 - t2 / 120.0;  // (t - sin t)/t^3
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / t2;
    c = (theta - std::sin(theta)) / (t2 * theta);
  }
}

}  // namespace

Vector3 log3(const Matrix3& R) {
  Eigen::Quaterniond quat(R);
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();
  const Vector3 vec = quat.vec();
  const double s = vec.norm();
  if (s < 1e-10) return 2.0 * vec / quat.w();
  return (2.0 * std::atan2(s, quat.w()) / s) * vec;
}

SE3 exp6(const Motion& twist) {
  const Vector3& w = twist.angular;
  const double theta = w.norm();
  double a, b, c;
  leftJacobianCoefficients(theta, a, b, c);
  const Matrix3 wx = skew(w);
  const Matrix3 wx2 = wx * wx;
  SE3 M;
  M.R = Matrix3::Identity() + a * wx + b * wx2;
  M.p = (Matrix3::Identity() + b * wx + c * wx2) * twist.linear;
  return M;
}

Motion log6(const SE3& M) {
  const Vector3 w = log3(M.R);
  const double theta = w.norm();
  const Matrix3 wx = skew(w);
  // V^-1 = I - 1/2 [w]x + d [w]x^2, d = (1 - a / (2 b)) / theta^2.
  double d;
  if (theta < 1e-4) {
    d = 1.0 / 12.0 + theta * theta / 720.0;
  } else {
    double a, b, c;
    leftJacobianCoefficients(theta, a, b, c);
    d = (1.0 - a / (2.0 * b)) / (theta * theta);
  }
  const Matrix3 Vinv = Matrix3::Identity() - 0.5 * wx + d * wx * wx;
  return {Vinv * M.p, w};
}

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
               Eigen::Ref<Eigen::VectorXd> q_out) {
  SE3 base;
  base.p = q.head<3>();
  const Eigen::Quaterniond q0(q[6], q[3], q[4], q[5]);
  base.R = q0.normalized().toRotationMatrix();
  const SE3 moved = base * exp6({dt * v.head<3>(), dt * v.segment<3>(3)});
  Eigen::Quaterniond q1(moved.R);
  q1.normalize();
  if (q1.coeffs().dot(q0.coeffs()) < 0.0) q1.coeffs() = -q1.coeffs();  // keep the hemisphere
  q_out.head<3>() = moved.p;
  q_out.segment<4>(3) = q1.coeffs();  // x y z w
  q_out.tail(model.nj) = q.tail(model.nj) + dt * v.tail(model.nj);
}

void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out) {
  auto place = [](const Eigen::Ref<const Eigen::VectorXd>& q) {
    SE3 M;
    M.p = q.head<3>();
    M.R = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
    return M;
  };
  const Motion xi = log6(place(q0).inverse() * place(q1));
  v_out.head<3>() = xi.linear;
  v_out.segment<3>(3) = xi.angular;
  v_out.tail(model.nj) = q1.tail(model.nj) - q0.tail(model.nj);
}

Eigen::VectorXd neutralConfiguration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[6] = 1.0;
  return q;
}

std::string checkState(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (q.size() != model.nq)
    return "q has " + std::to_string(q.size()) + " entries, the model needs " +
           std::to_string(model.nq);
  if (v.size() != model.nv)
    return "v has " + std::to_string(v.size()) + " entries, the model needs " +
           std::to_string(model.nv);
  for (int i = 0; i < model.nq; ++i)
    if (!std::isfinite(q[i])) return "q[" + std::to_string(i) + "] is not finite";
  for (int i = 0; i < model.nv; ++i)
    if (!std::isfinite(v[i])) return "v[" + std::to_string(i) + "] is not finite";
  const double n = q.segment<4>(3).norm();
  if (std::abs(n - 1.0) > 1e-3)
    return "the base quaternion q[3:7] has norm " + std::to_string(n) + ", not 1";
  return {};
}

}  // namespace passid::dynamics
