// computeCycleTerms: one kinematic pass shared by CRBA, the nonlinear effects and centroidal terms.
#include "passid/dynamics/cycle.hpp"

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/rnea.hpp"

namespace passid::dynamics {

void computeCycleTerms(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  forwardKinematics(model, data, q, v);  // data.a = drifts
  detail::foldGravity(model, data);
  detail::newtonEulerBackward(model, data, data.nle, true);
  computeJointJacobians(model, data);
  detail::compositeRigidBody(model, data);
  detail::centroidalFromBaseRows(model, data, v);
  updateFramePlacements(model, data);
}

}  // namespace passid::dynamics
