// Kinetic and potential energy of the robot (the storage function's mechanical part, Sec. IV).
#pragma once

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// 1/2 sum_i v_i^T I_i v_i, after forwardKinematics with v.
double kineticEnergy(const Model& model, const Data& data);
/// -sum_i m_i g^T c_i (zero at world height 0), after forwardKinematics.
double potentialEnergy(const Model& model, const Data& data);

}  // namespace passid::dynamics
