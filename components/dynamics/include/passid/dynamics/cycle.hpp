// The per-control-cycle bundle: everything the whole-body controller reads from the dynamics.
#pragma once

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// One pass for the controller (allocation-free): placements, twists and drift accelerations
/// (forward kinematics with a = 0), frame placements, joint Jacobians, M (CRBA), h (nonlinear
/// effects), com with its Jacobian and drift, Ag, hg and dAg*v. Frame Jacobians and drifts are
/// then read with frameJacobian() and frameDrift().
void computeCycleTerms(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace passid::dynamics
