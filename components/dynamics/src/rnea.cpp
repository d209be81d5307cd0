// RNEA: forward pass of twists/accelerations, backward pass of body wrenches.
#include "passid/dynamics/rnea.hpp"

#include "passid/dynamics/kinematics.hpp"

namespace passid::dynamics {
namespace detail {

void foldGravity(const Model& model, Data& data) {
  for (int i = 0; i < model.nbodies(); ++i) {
    data.a_gf[i] = data.a[i];
    data.a_gf[i].linear.noalias() -= data.oMi[i].R.transpose() * model.gravity;
  }
}

void newtonEulerBackward(const Model& model, Data& data, Eigen::Ref<Eigen::VectorXd> out,
                         bool twists) {
  for (int i = 0; i < model.nbodies(); ++i) {
    const Inertia& I = model.inertia[i];
    data.f[i] = I * data.a_gf[i];
    if (twists) data.f[i] += crossForce(data.v[i], I * data.v[i]);
  }
  for (int i = model.nbodies() - 1; i > 0; --i) {
    out[Model::idx_v(i)] = model.axis[i].dot(data.f[i].angular);
    data.f[model.parent[i]] += data.liMi[i].act(data.f[i]);
  }
  out.head<3>() = data.f[0].linear;
  out.segment<3>(3) = data.f[0].angular;
}

}  // namespace detail

const Eigen::VectorXd& rnea(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a) {
  forwardKinematics(model, data, q, v, a);
  detail::foldGravity(model, data);
  detail::newtonEulerBackward(model, data, data.tau, true);
  return data.tau;
}

const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  forwardKinematics(model, data, q, v);
  detail::foldGravity(model, data);
  detail::newtonEulerBackward(model, data, data.nle, true);
  return data.nle;
}

const Eigen::VectorXd& computeGeneralizedGravity(const Model& model, Data& data,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  for (int i = 0; i < model.nbodies(); ++i) {
    data.a_gf[i].angular.setZero();
    data.a_gf[i].linear.noalias() = -(data.oMi[i].R.transpose() * model.gravity);
  }
  detail::newtonEulerBackward(model, data, data.g, false);
  return data.g;
}

}  // namespace passid::dynamics
