// Forward kinematics and frame quantities on the free-flyer + revolute tree.
#include "passid/dynamics/kinematics.hpp"

namespace passid::dynamics {
namespace {

SE3 basePlacement(const Eigen::Ref<const Eigen::VectorXd>& q) {
  SE3 M;
  M.p = q.head<3>();
  M.R = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
  return M;
}

void placements(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  data.oMi[0] = data.liMi[0] = basePlacement(q);
  for (int i = 1; i < model.nbodies(); ++i) {
    const SE3& Jp = model.joint_placement[i];
    SE3& li = data.liMi[i];
    li.R.noalias() = Jp.R * axisAngle(model.axis[i], q[Model::idx_q(i)]);
    li.p = Jp.p;
    data.oMi[i] = data.oMi[model.parent[i]] * li;
  }
}

/// Body twists and accelerations: v_i = iXp v_p + S qd, a_i = iXp a_p + v_i x S qd + S qdd.
void motions(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
             const Eigen::Ref<const Eigen::VectorXd>* a) {
  data.v[0] = {v.segment<3>(0), v.segment<3>(3)};
  data.a[0] = a ? Motion{a->segment<3>(0), a->segment<3>(3)} : Motion::Zero();
  for (int i = 1; i < model.nbodies(); ++i) {
    const int p = model.parent[i];
    const Vector3 w_joint = model.axis[i] * v[Model::idx_v(i)];
    Motion vi = data.liMi[i].actInv(data.v[p]);
    Motion ai = data.liMi[i].actInv(data.a[p]);
    ai.linear += vi.linear.cross(w_joint);
    ai.angular += vi.angular.cross(w_joint);
    if (a) ai.angular += model.axis[i] * (*a)[Model::idx_v(i)];
    vi.angular += w_joint;
    data.v[i] = vi;
    data.a[i] = ai;
  }
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  placements(model, data, q);
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  placements(model, data, q);
  motions(model, data, v, nullptr);
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v,
                       const Eigen::Ref<const Eigen::VectorXd>& a) {
  placements(model, data, q);
  motions(model, data, v, &a);
}

void updateFramePlacements(const Model& model, Data& data) {
  for (std::size_t k = 0; k < model.frames.size(); ++k)
    data.oMf[k] = data.oMi[model.frames[k].body] * model.frames[k].placement;
}

SE3 framePlacement(const Model& model, const Data& data, int frame) {
  const Frame& f = model.frames[frame];
  return data.oMi[f.body] * f.placement;
}

Motion frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  const Frame& f = model.frames[frame];
  const Motion local = f.placement.actInv(data.v[f.body]);
  switch (rf) {
    case ReferenceFrame::Local:
      return local;
    case ReferenceFrame::LocalWorldAligned: {
      const Matrix3 R = data.oMi[f.body].R * f.placement.R;
      return {R * local.linear, R * local.angular};
    }
    case ReferenceFrame::World:
      break;
  }
  return data.oMi[f.body].act(data.v[f.body]);
}

Motion frameAcceleration(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  const Frame& f = model.frames[frame];
  if (rf == ReferenceFrame::World) return data.oMi[f.body].act(data.a[f.body]);
  const Motion v = f.placement.actInv(data.v[f.body]);
  Motion acc = f.placement.actInv(data.a[f.body]);
  acc.linear += v.angular.cross(v.linear);  // spatial -> classical
  if (rf == ReferenceFrame::Local) return acc;
  const Matrix3 R = data.oMi[f.body].R * f.placement.R;
  return {R * acc.linear, R * acc.angular};
}

void computeJointJacobians(const Model& model, Data& data) {
  const SE3& base = data.oMi[0];
  for (int k = 0; k < 3; ++k) {
    const Vector3 axis = base.R.col(k);
    data.J.col(k) << axis, Vector3::Zero();
    data.J.col(3 + k) << base.p.cross(axis), axis;
  }
  for (int i = 1; i < model.nbodies(); ++i) {
    const Vector3 w = data.oMi[i].R * model.axis[i];
    data.J.col(Model::idx_v(i)) << data.oMi[i].p.cross(w), w;
  }
}

void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                   Eigen::Ref<Matrix6X> J) {
  const Frame& f = model.frames[frame];
  const SE3 oMf = data.oMi[f.body] * f.placement;
  J.setZero();
  auto fill = [&](int col) {
    const Vector3 w = data.J.col(col).tail<3>();
    const Vector3 lin = data.J.col(col).head<3>();
    switch (rf) {
      case ReferenceFrame::World:
        J.col(col) = data.J.col(col);
        break;
      case ReferenceFrame::LocalWorldAligned:
        J.col(col) << lin + w.cross(oMf.p), w;
        break;
      case ReferenceFrame::Local:
        J.col(col) << oMf.R.transpose() * (lin + w.cross(oMf.p)), oMf.R.transpose() * w;
        break;
    }
  };
  for (int col = 0; col < 6; ++col) fill(col);
  for (int b : model.support[f.body])
    if (b > 0) fill(Model::idx_v(b));
}

}  // namespace passid::dynamics
