// CRBA: composite inertias from the leaves up; each column walks the support path.
#include "passid/dynamics/crba.hpp"

#include "passid/dynamics/kinematics.hpp"

namespace passid::dynamics {
namespace detail {

void compositeRigidBody(const Model& model, Data& data) {
  for (int i = 0; i < model.nbodies(); ++i) data.Ycrb[i] = model.inertia[i];
  Eigen::MatrixXd& M = data.M;
  for (int i = model.nbodies() - 1; i > 0; --i) {
    const int iv = Model::idx_v(i);
    // F = Ycrb_i S_i, with S_i = [0; axis].
    const Inertia& Y = data.Ycrb[i];
    const Vector3& k = model.axis[i];
    Force F{k.cross(Y.first_moment), Y.rotational * k};
    M(iv, iv) = k.dot(F.angular);
    int j = i;
    while (model.parent[j] > 0) {
      F = data.liMi[j].act(F);
      j = model.parent[j];
      const double m = model.axis[j].dot(F.angular);
      M(Model::idx_v(j), iv) = m;
      M(iv, Model::idx_v(j)) = m;
    }
    F = data.liMi[j].act(F);
    M.block<3, 1>(0, iv) = F.linear;
    M.block<3, 1>(3, iv) = F.angular;
    M.block<1, 3>(iv, 0) = F.linear.transpose();
    M.block<1, 3>(iv, 3) = F.angular.transpose();
    data.Ycrb[model.parent[i]] += Y.transformedBy(data.liMi[i]);
  }
  M.topLeftCorner<6, 6>() = data.Ycrb[0].toMatrix();
}

}  // namespace detail

const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  detail::compositeRigidBody(model, data);
  return data.M;
}

}  // namespace passid::dynamics
