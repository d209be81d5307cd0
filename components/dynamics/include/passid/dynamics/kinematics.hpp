// Forward kinematics, frame placements/velocities/accelerations, Jacobians and drifts.
#pragma once

#include <Eigen/Core>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// How a frame quantity is expressed (linear part first in every 6-vector).
enum class ReferenceFrame {
  Local,              ///< at the frame's origin, in the frame's axes
  World,              ///< spatial: at the world origin, in world axes
  LocalWorldAligned,  ///< at the frame's origin, in world axes
};

/// Placements liMi, oMi of every body.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);
/// Placements and body twists; data.a is set to the drift accelerations (joint accelerations 0).
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);
/// Placements, twists and spatial accelerations for the generalized acceleration a.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v,
                       const Eigen::Ref<const Eigen::VectorXd>& a);

/// data.oMf for every frame (after forwardKinematics).
void updateFramePlacements(const Model& model, Data& data);
/// World placement of one frame (after forwardKinematics).
SE3 framePlacement(const Model& model, const Data& data, int frame);

/// Frame twist (after forwardKinematics with v).
Motion frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame rf);
/// Frame acceleration after forwardKinematics with a: classical (d/dt of the origin's world
/// velocity and of the angular velocity, in the frame's or world axes) for Local and
/// LocalWorldAligned; spatial (d/dt of the World twist) for World.
Motion frameAcceleration(const Model& model, const Data& data, int frame, ReferenceFrame rf);
/// Jdot*v of the frame (the same acceleration at a = 0), valid after forwardKinematics(q, v),
/// so that frameAcceleration = J(rf) a + frameDrift(rf).
inline Motion frameDrift(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  return frameAcceleration(model, data, frame, rf);
}

/// data.J, the joint Jacobian in the World convention (after forwardKinematics).
void computeJointJacobians(const Model& model, Data& data);
/// The 6 x nv Jacobian of a frame (after computeJointJacobians); columns outside the frame's
/// support are zero.
void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                   Eigen::Ref<Matrix6X> J);

}  // namespace passid::dynamics
