// Forward dynamics through the nonlinear effects, CRBA and an in-place Cholesky of M.
#include "passid/dynamics/forward_dynamics.hpp"

#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/rnea.hpp"

namespace passid::dynamics {

const Eigen::VectorXd& forwardDynamics(const Model& model, Data& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& v,
                                       const Eigen::Ref<const Eigen::VectorXd>& tau) {
  nonLinearEffects(model, data, q, v);
  detail::compositeRigidBody(model, data);
  data.llt.compute(data.M);
  data.rhs = tau - data.nle;
  data.ddq = data.rhs;
  data.llt.solveInPlace(data.ddq);
  return data.ddq;
}

}  // namespace passid::dynamics
