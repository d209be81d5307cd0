// Joint-space inertia matrix M(q) by the composite rigid-body algorithm.
#pragma once

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// M(q) into data.M (full, symmetric); also fills the composite inertias data.Ycrb.
const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q);

namespace detail {
/// CRBA from the placements data.oMi already computed.
void compositeRigidBody(const Model& model, Data& data);
}  // namespace detail

}  // namespace passid::dynamics
