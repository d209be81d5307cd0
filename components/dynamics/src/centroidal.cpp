// Centroidal momentum from the base rows of M and h: Ag = X*_{G<-base} M[0:6, :].
#include "passid/dynamics/centroidal.hpp"

#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/rnea.hpp"

namespace passid::dynamics {

const Vector3& centerOfMass(const Model& model, Data& data) {
  Vector3 moment = Vector3::Zero();
  for (int i = 0; i < model.nbodies(); ++i)
    moment += model.inertia[i].mass * data.oMi[i].act(model.inertia[i].com());
  data.com = moment / model.total_mass;
  return data.com;
}

namespace detail {

void centroidalFromBaseRows(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& v) {
  const SE3& base = data.oMi[0];
  const double m = model.total_mass;
  data.com = base.p + data.Ycrb[0].com();
  // Forces in the base frame -> world axes at the com: f' = R f, n' = R n + p x R f.
  const Vector3 p = base.p - data.com;
  const Matrix3 px = skew(p);
  const auto Mlin = data.M.topRows<3>();
  const auto Mang = data.M.middleRows<3>(3);
  data.Ag.topRows<3>().noalias() = base.R * Mlin;
  data.Ag.bottomRows<3>().noalias() = base.R * Mang;
  data.Ag.bottomRows<3>().noalias() += px * data.Ag.topRows<3>();
  data.hg.noalias() = data.Ag * v;
  data.Jcom = data.Ag.topRows<3>() / m;
  data.vcom = data.hg.head<3>() / m;

  const Force f0{data.nle.head<3>(), data.nle.segment<3>(3)};
  const Vector3 fl = base.R * f0.linear;
  data.dAg_v.head<3>() = fl + m * model.gravity;             // remove the weight
  data.dAg_v.tail<3>() = base.R * f0.angular + p.cross(fl);  // weight has no moment at the com
  data.acom_drift = data.dAg_v.head<3>() / m;
}

}  // namespace detail

void computeCentroidal(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  nonLinearEffects(model, data, q, v);
  detail::compositeRigidBody(model, data);
  detail::centroidalFromBaseRows(model, data, v);
}

}  // namespace passid::dynamics
