// Shared fixtures of the wbc tests: TALOS, half-sitting, the default controller.
#pragma once

#include <string>

#include "passid/dynamics/urdf_loader.hpp"
#include "passid/wbc/controller_config.hpp"

namespace passid::wbc::testing {

inline const dynamics::Model& talos() {
  static const dynamics::Model model =
      dynamics::buildModelFromUrdfFile(std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf");
  return model;
}

inline std::string controllerConfig() {
  return std::string(PASSID_CONFIG_DIR) + "/controller/talos.yaml";
}

/// Half-sitting from config/robots/talos/talos.yaml, in model joint order.
inline Eigen::VectorXd halfSitting() {
  const dynamics::Model& m = talos();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q.head<7>() << 0.0, 0.0, 1.01927, 0.0, 0.0, 0.0, 1.0;
  const std::pair<const char*, double> joints[] = {
      {"leg_left_3_joint", -0.411354},  {"leg_left_4_joint", 0.859395},
      {"leg_left_5_joint", -0.448041},  {"leg_left_6_joint", -0.001708},
      {"leg_right_3_joint", -0.411354}, {"leg_right_4_joint", 0.859395},
      {"leg_right_5_joint", -0.448041}, {"leg_right_6_joint", -0.001708},
      {"torso_2_joint", 0.006761},      {"arm_left_1_joint", 0.25847},
      {"arm_left_2_joint", 0.173046},   {"arm_left_3_joint", -0.0002},
      {"arm_left_4_joint", -0.525366},  {"arm_left_7_joint", 0.1},
      {"arm_right_1_joint", -0.25847},  {"arm_right_2_joint", -0.173046},
      {"arm_right_3_joint", 0.0002},    {"arm_right_4_joint", -0.525366},
      {"arm_right_7_joint", 0.1}};
  for (const auto& [name, value] : joints) q[7 + m.jointId(name).value()] = value;
  return q;
}

}  // namespace passid::wbc::testing
