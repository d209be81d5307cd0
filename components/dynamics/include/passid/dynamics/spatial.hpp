// Spatial algebra for rigid bodies: placements (SE3), twists, wrenches and inertias.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace passid::dynamics {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// Skew-symmetric matrix [x]_x such that [x]_x y = x cross y.
inline Matrix3 skew(const Vector3& x) {
  Matrix3 s;
  s << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return s;
}

/// A spatial motion (twist or acceleration) at a frame's origin, in that frame's axes.
/// Ordered linear first, like the Jacobians: [v; w].
struct Motion {
  Vector3 linear = Vector3::Zero();
  Vector3 angular = Vector3::Zero();

  static Motion Zero() { return {}; }
  Vector6 toVector() const {
    Vector6 m;
    m << linear, angular;
    return m;
  }
  Motion operator+(const Motion& o) const { return {linear + o.linear, angular + o.angular}; }
  Motion& operator+=(const Motion& o) {
    linear += o.linear;
    angular += o.angular;
    return *this;
  }
};

/// A spatial force (wrench) at a frame's origin, in that frame's axes: [f; n].
struct Force {
  Vector3 linear = Vector3::Zero();
  Vector3 angular = Vector3::Zero();

  static Force Zero() { return {}; }
  Vector6 toVector() const {
    Vector6 f;
    f << linear, angular;
    return f;
  }
  Force& operator+=(const Force& o) {
    linear += o.linear;
    angular += o.angular;
    return *this;
  }
};

/// Motion cross product m1 x m2 (the derivative of m2 in a frame moving with m1).
inline Motion cross(const Motion& m1, const Motion& m2) {
  return {m1.angular.cross(m2.linear) + m1.linear.cross(m2.angular), m1.angular.cross(m2.angular)};
}

/// Dual cross product m x* f.
inline Force crossForce(const Motion& m, const Force& f) {
  return {m.angular.cross(f.linear), m.angular.cross(f.angular) + m.linear.cross(f.linear)};
}

/// A rigid placement aMb: a point x_b in frame b is R x_b + p in frame a.
struct SE3 {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();

  static SE3 Identity() { return {}; }

  SE3 operator*(const SE3& b) const { return {R * b.R, R * b.p + p}; }
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  Vector3 act(const Vector3& x) const { return R * x + p; }

  /// Motion expressed in b -> expressed in a.
  Motion act(const Motion& m) const {
    const Vector3 w = R * m.angular;
    return {R * m.linear + p.cross(w), w};
  }
  /// Motion expressed in a -> expressed in b.
  Motion actInv(const Motion& m) const {
    return {R.transpose() * (m.linear - p.cross(m.angular)), R.transpose() * m.angular};
  }
  /// Force expressed in b -> expressed in a.
  Force act(const Force& f) const {
    const Vector3 fl = R * f.linear;
    return {fl, R * f.angular + p.cross(fl)};
  }
  /// Force expressed in a -> expressed in b.
  Force actInv(const Force& f) const {
    return {R.transpose() * f.linear, R.transpose() * (f.angular - p.cross(f.linear))};
  }

  /// The 6x6 matrix that maps motions in b to motions in a (linear first).
  Matrix6 toActionMatrix() const {
    Matrix6 X;
    X << R, skew(p) * R, Matrix3::Zero(), R;
    return X;
  }
};

/// Rigid-body inertia about a frame's origin, linear in the mass distribution so that
/// composite inertias are plain sums: mass m, first moment h = m c, rotational inertia
/// I about the origin (not the centre of mass).
struct Inertia {
  double mass = 0.0;
  Vector3 first_moment = Vector3::Zero();
  Matrix3 rotational = Matrix3::Zero();

  static Inertia Zero() { return {}; }

  /// From the usual figures: mass, centre of mass c and inertia about the centre of mass.
  static Inertia FromCom(double m, const Vector3& c, const Matrix3& inertia_at_com) {
    const Matrix3 cx = skew(c);
    return {m, m * c, inertia_at_com - m * cx * cx};
  }
  Vector3 com() const { return mass > 0.0 ? Vector3(first_moment / mass) : Vector3::Zero(); }
  /// Rotational inertia about the centre of mass.
  Matrix3 inertiaAtCom() const {
    if (mass <= 0.0) return rotational;
    const Vector3 c = com();
    const Matrix3 cx = skew(c);
    return rotational + mass * cx * cx;
  }

  Inertia& operator+=(const Inertia& o) {
    mass += o.mass;
    first_moment += o.first_moment;
    rotational += o.rotational;
    return *this;
  }

  /// Momentum of the body moving with twist m: [m v + w x h; h x v + I w].
  Force operator*(const Motion& m) const {
    return {mass * m.linear + m.angular.cross(first_moment),
            first_moment.cross(m.linear) + rotational * m.angular};
  }

  /// This inertia (given in frame b) expressed in frame a, with aMb = M.
  Inertia transformedBy(const SE3& M) const {
    // I' = R I R^T - [p]x[h']x - [h']x[p]x - m [p]x^2 with h' = R h, written with outer
    // products ([a]x[b]x = b a^T - (a.b) 1).
    const Vector3 hy = M.R * first_moment;
    const Vector3& p = M.p;
    Inertia out;
    out.mass = mass;
    out.first_moment = hy + mass * p;
    const Vector3 hm = hy + mass * p;  // h' + m p, so that -p h'^T - h' p^T - m p p^T ...
    out.rotational.noalias() = M.R * rotational * M.R.transpose();
    out.rotational.noalias() -= p * hm.transpose() + hy * p.transpose();
    out.rotational.diagonal().array() += 2.0 * hy.dot(p) + mass * p.squaredNorm();
    return out;
  }

  /// The 6x6 spatial inertia matrix (linear first).
  Matrix6 toMatrix() const {
    Matrix6 I;
    const Matrix3 hx = skew(first_moment);
    I << mass * Matrix3::Identity(), -hx, hx, rotational;
    return I;
  }
};

/// Rotation of angle theta about the unit axis k (Rodrigues).
inline Matrix3 axisAngle(const Vector3& k, double theta) {
  const double s = std::sin(theta), c = std::cos(theta), t = 1.0 - c;
  Matrix3 R;
  R << t * k.x() * k.x() + c, t * k.x() * k.y() - s * k.z(), t * k.x() * k.z() + s * k.y(),
      t * k.x() * k.y() + s * k.z(), t * k.y() * k.y() + c, t * k.y() * k.z() - s * k.x(),
      t * k.x() * k.z() - s * k.y(), t * k.y() * k.z() + s * k.x(), t * k.z() * k.z() + c;
  return R;
}

}  // namespace passid::dynamics
