// The robot as the page draws it: the links' primitive shapes from a robot_description's URDF and
// their world poses from a RobotState (forward kinematics of passid's own model).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"
#include "passid_msgs/Robot.h"

namespace passid::view {

class RobotScene {
 public:
  /// Raises std::runtime_error naming `source` when the URDF cannot be read, has a mesh
  /// collision, or names a wrench frame it lacks.
  RobotScene(const std::string& urdf, const std::vector<std::string>& wrench_names,
             const std::vector<std::string>& wrench_frames, const std::string& source);
  static RobotScene fromDescription(const msg::RobotDescription& d);

  /// The "model" message (web/PROTOCOL.md): the links that have shapes, in a fixed order.
  nlohmann::json modelMessage(const std::string& robot_name) const;
  /// The "pose" message of a state: every model link's world pose, the contact forces at their
  /// sensors (world frame), the hand target and the CoM when given. Returns false (and why) when
  /// the state is unusable (joint count, a non-finite value): nothing is drawn from it.
  bool poseMessage(const msg::RobotState& state, const std::optional<Eigen::Vector3d>& hand_target,
                   const std::optional<Eigen::Vector3d>& com, nlohmann::json& out,
                   std::string& why);
  int jointCount() const { return model_.nj; }

 private:
  struct Link {
    std::string name;
    int frame = 0;
    nlohmann::json shapes;
  };
  dynamics::Model model_;
  dynamics::Data data_;
  std::vector<Link> links_;
  std::vector<std::pair<std::string, int>> wrench_frames_;  // sensor name, model frame
  Eigen::VectorXd q_, v_;
};

}  // namespace passid::view
