// Sizes every Data buffer from the Model.
#include "passid/dynamics/data.hpp"

namespace passid::dynamics {

Data::Data(const Model& model)
    : liMi(model.nbodies()),
      oMi(model.nbodies()),
      v(model.nbodies()),
      a(model.nbodies()),
      a_gf(model.nbodies()),
      f(model.nbodies()),
      S(model.nbodies()),
      Ycrb(model.nbodies()),
      oMf(model.frames.size()),
      M(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      nle(Eigen::VectorXd::Zero(model.nv)),
      g(Eigen::VectorXd::Zero(model.nv)),
      tau(Eigen::VectorXd::Zero(model.nv)),
      ddq(Eigen::VectorXd::Zero(model.nv)),
      rhs(Eigen::VectorXd::Zero(model.nv)),
      llt(model.nv),
      J(Matrix6X::Zero(6, model.nv)),
      Jcom(Matrix3X::Zero(3, model.nv)),
      Ag(Matrix6X::Zero(6, model.nv)) {}

}  // namespace passid::dynamics
