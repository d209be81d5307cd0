// Shared helpers of the plant tests: the default config and a joint PD + gravity compensation.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/data.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/model.hpp"
#include "passid/dynamics/rnea.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/plant_config.hpp"

namespace passid::sim_bridge::test {

inline std::string configPath(const std::string& relative) {
  return (std::filesystem::path(PASSID_CONFIG_DIR) / relative).string();
}
inline std::string defaultPlantConfig() {
  return configPath("sim/talos_plant.yaml");
}

/// Joint PD about a reference posture plus gravity compensation from passid::dynamics. With
/// `soles` given, the weight is carried by the sole frames (minimum-norm wrenches that balance
/// the base rows of g), otherwise the base is assumed held. Gains: Kp = 10 x the effort limit,
/// critically damped, both capped so that the explicit 1 kHz loop stays stable on light joints.
class PdGravityController {
 public:
  PdGravityController(const dynamics::Model& model, const Eigen::VectorXd& q_ref,
                      std::vector<std::string> soles, double dt, double kp_scale = 50.0)
      : model_(model),
        data_(model),
        q_ref_(q_ref),
        kp_(model.nj),
        kd_(model.nj),
        Jc_(6 * soles.size(), model.nv),
        J_(6, model.nv),
        tau_(model.nj) {
    for (const auto& s : soles) soles_.push_back(model.requireFrame(s));
    const Eigen::MatrixXd M = dynamics::crba(model_, data_, q_ref_);
    const Eigen::MatrixXd Minv = M.llt().solve(Eigen::MatrixXd::Identity(model.nv, model.nv));
    for (int j = 0; j < model.nj; ++j) {
      const double inertia = 1.0 / Minv(6 + j, 6 + j);
      kp_[j] = std::min(kp_scale * model.effort_limit[j], 0.1 * inertia / (dt * dt));
      kd_[j] = std::min(2.0 * std::sqrt(kp_[j] * inertia), 0.3 * inertia / dt);
    }
  }

  const Eigen::VectorXd& operator()(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    const int nj = model_.nj;
    const Eigen::VectorXd& g = dynamics::computeGeneralizedGravity(model_, data_, q);
    tau_ = g.tail(nj);
    if (!soles_.empty()) {
      dynamics::forwardKinematics(model_, data_, q);
      dynamics::computeJointJacobians(model_, data_);
      for (std::size_t i = 0; i < soles_.size(); ++i) {
        dynamics::frameJacobian(model_, data_, soles_[i],
                                dynamics::ReferenceFrame::LocalWorldAligned, J_);
        Jc_.middleRows(6 * i, 6) = J_;
      }
      const Eigen::MatrixXd Jb = Jc_.leftCols(6);
      const Eigen::VectorXd f = Jb * (Jb.transpose() * Jb).ldlt().solve(g.head<6>());
      tau_ -= Jc_.rightCols(nj).transpose() * f;
    }
    tau_ += kp_.cwiseProduct(q_ref_.tail(nj) - q.tail(nj)) - kd_.cwiseProduct(v.tail(nj));
    return tau_;
  }

 private:
  const dynamics::Model& model_;
  dynamics::Data data_;
  Eigen::VectorXd q_ref_;
  Eigen::VectorXd kp_, kd_;
  std::vector<int> soles_;
  Eigen::MatrixXd Jc_;
  dynamics::Matrix6X J_;
  Eigen::VectorXd tau_;
};

}  // namespace passid::sim_bridge::test
