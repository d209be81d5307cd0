// CRBA in world axes at the base origin: composite inertias are plain sums, and every entry
// M(j, i) is one 6-dot of joint j's twist axis with the subtree wrench of joint i.
#include "passid/dynamics/crba.hpp"

#include "passid/dynamics/kinematics.hpp"

namespace passid::dynamics {
namespace detail {

void compositeRigidBody(const Model& model, Data& data) {
  // Composite inertias and joint axes are expressed in world axes at the base origin (not the
  // world origin), so that lever arms stay small wherever the robot stands.
  const int nb = model.nbodies();
  const SE3& base = data.oMi[0];
  for (int i = 0; i < nb; ++i)
    data.Ycrb[i] = model.inertia[i].transformedBy(SE3{data.oMi[i].R, data.oMi[i].p - base.p});
  for (int i = nb - 1; i > 0; --i) data.Ycrb[model.parent[i]] += data.Ycrb[i];

  Eigen::MatrixXd& M = data.M;
  for (int i = 1; i < nb; ++i) {  // joint twist axes at the base origin, world axes
    const Vector3 w = data.oMi[i].R * model.axis[i];
    data.S[i] = Motion{(data.oMi[i].p - base.p).cross(w), w};
  }
  for (int i = nb - 1; i > 0; --i) {
    const int iv = Model::idx_v(i);
    const Force F = data.Ycrb[i] * data.S[i];
    for (int j : model.support[i]) {
      if (j == 0) continue;
      const Motion& Sj = data.S[j];
      const double mji = Sj.linear.dot(F.linear) + Sj.angular.dot(F.angular);
      M(Model::idx_v(j), iv) = mji;
      M(iv, Model::idx_v(j)) = mji;
    }
    const Vector3 fl = base.R.transpose() * F.linear, fa = base.R.transpose() * F.angular;
    M.block<3, 1>(0, iv) = fl;
    M.block<3, 1>(3, iv) = fa;
    M.block<1, 3>(iv, 0) = fl.transpose();
    M.block<1, 3>(iv, 3) = fa.transpose();
  }
  M.topLeftCorner<6, 6>() =
      data.Ycrb[0].transformedBy(SE3{base.R.transpose(), Vector3::Zero()}).toMatrix();
}

}  // namespace detail

const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  detail::compositeRigidBody(model, data);
  return data.M;
}

}  // namespace passid::dynamics
