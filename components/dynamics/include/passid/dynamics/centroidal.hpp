// Centre of mass, its Jacobian and drift; centroidal momentum matrix Ag and dAg*v (eq. 5).
#pragma once

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// Centre of mass in the world (after forwardKinematics); writes data.com.
const Vector3& centerOfMass(const Model& model, Data& data);

/// Every centroidal quantity for the state (q, v): com, vcom, Jcom, com drift, Ag, hg, dAg*v.
/// Runs forward kinematics, CRBA and the nonlinear effects (data.M and data.nle are filled).
void computeCentroidal(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);

namespace detail {
/// Centroidal quantities read off the base rows of data.M and data.nle (which must be those
/// of the current (q, v)): the base rows of M map v to the total momentum in the base frame,
/// and the base rows of h are its rate at a = 0 plus the weight.
void centroidalFromBaseRows(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& v);
}  // namespace detail

}  // namespace passid::dynamics
