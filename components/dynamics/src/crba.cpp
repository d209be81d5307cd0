// CRBA in world coordinates: composite inertias are summed in the world frame, so that every
// entry M(j, i) is one 6-dot of joint j's world twist axis with the subtree wrench of joint i.
#include "passid/dynamics/crba.hpp"

#include "passid/dynamics/kinematics.hpp"

namespace passid::dynamics {
namespace detail {

void compositeRigidBody(const Model& model, Data& data) {
  const int nb = model.nbodies();
  for (int i = 0; i < nb; ++i) data.Ycrb[i] = model.inertia[i].transformedBy(data.oMi[i]);
  for (int i = nb - 1; i > 0; --i) data.Ycrb[model.parent[i]] += data.Ycrb[i];

  Eigen::MatrixXd& M = data.M;
  const SE3& base = data.oMi[0];
  for (int i = nb - 1; i > 0; --i) {
    const int iv = Model::idx_v(i);
    const Motion S{data.J.col(iv).head<3>(), data.J.col(iv).tail<3>()};
    const Force F = data.Ycrb[i] * S;  // world wrench at the origin
    for (int j : model.support[i]) {
      if (j == 0) continue;
      const int jv = Model::idx_v(j);
      const double mji =
          data.J.col(jv).head<3>().dot(F.linear) + data.J.col(jv).tail<3>().dot(F.angular);
      M(jv, iv) = mji;
      M(iv, jv) = mji;
    }
    const Force Fb = base.actInv(F);
    M.block<3, 1>(0, iv) = Fb.linear;
    M.block<3, 1>(3, iv) = Fb.angular;
    M.block<1, 3>(iv, 0) = Fb.linear.transpose();
    M.block<1, 3>(iv, 3) = Fb.angular.transpose();
  }
  M.topLeftCorner<6, 6>() = data.Ycrb[0].transformedBy(base.inverse()).toMatrix();
}

}  // namespace detail

const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  computeJointJacobians(model, data);
  detail::compositeRigidBody(model, data);
  return data.M;
}

}  // namespace passid::dynamics
