// Forward dynamics a = M^-1 (tau - h) by Cholesky of M, for tests and plant consistency checks.
#pragma once

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// Accelerations (nv) under generalized forces tau (nv, base rows = external base wrench in
/// the base frame, usually 0); writes data.ddq, data.M and data.nle.
const Eigen::VectorXd& forwardDynamics(const Model& model, Data& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& v,
                                       const Eigen::Ref<const Eigen::VectorXd>& tau);

}  // namespace passid::dynamics
