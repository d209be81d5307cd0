// Configuration-space operations on SE(3) x R^nj: integrate, difference, checks.
#pragma once

#include <string>

#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// SO(3) logarithm: the rotation vector of R (robust near 0 and pi).
Vector3 log3(const Matrix3& R);
/// SE(3) exponential of the body twist (linear first) and its inverse.
SE3 exp6(const Motion& twist);
Motion log6(const SE3& M);

/// q_out = q (+) v dt: the base moves along its body twist, the joints add v dt.
void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
               Eigen::Ref<Eigen::VectorXd> q_out);
/// The v such that integrate(q0, v, 1) == q1.
void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out);

/// Base at the origin with identity orientation, joints at 0.
Eigen::VectorXd neutralConfiguration(const Model& model);

/// Why (q, v) is not a valid state (wrong size, non-finite value, quaternion far from unit
/// norm), or an empty string when it is.
std::string checkState(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace passid::dynamics
