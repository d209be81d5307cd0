// Inverse dynamics by the recursive Newton-Euler algorithm: tau = M(q) a + h(q, v) (eq. 2).
#pragma once

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// Generalized forces tau (nv) that produce acceleration a; also writes data.tau.
const Eigen::VectorXd& rnea(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a);
/// h(q, v) = C(q, v) v + g(q), into data.nle.
const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& v);
/// g(q), into data.g.
const Eigen::VectorXd& computeGeneralizedGravity(const Model& model, Data& data,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q);

namespace detail {
/// Newton-Euler backward pass from data.v, data.a_gf (placements already in data.liMi):
/// writes the generalized forces into out. With twists = false the velocity terms are left
/// out (gravity only).
void newtonEulerBackward(const Model& model, Data& data, Eigen::Ref<Eigen::VectorXd> out,
                         bool twists);
/// Gravity expressed as a (pseudo) acceleration of each body: a_gf[i] = a[i] - g in body i.
void foldGravity(const Model& model, Data& data);
}  // namespace detail

}  // namespace passid::dynamics
