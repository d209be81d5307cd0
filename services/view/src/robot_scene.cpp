// Shapes from sim_bridge's URDF reader, link poses from dynamics' forward kinematics; numbers of
// the pose message rounded to 0.01 mm / 1e-5 (what a screen shows) to keep frames small.
#include "passid/view/robot_scene.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/sim_bridge/robot_geometry.hpp"
#include "passid/wbc_messages/state_messages.hpp"

namespace passid::view {
namespace {

double r5(double x) {
  return std::round(x * 1e5) / 1e5;
}

nlohmann::json vec(const Eigen::Vector3d& p) {
  return {r5(p.x()), r5(p.y()), r5(p.z())};
}
nlohmann::json quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {r5(q.x()), r5(q.y()), r5(q.z()), r5(q.w())};
}

nlohmann::json shapeJson(const sim_bridge::CollisionShape& s) {
  nlohmann::json j;
  switch (s.type) {
    case sim_bridge::CollisionShape::Type::Box:
      j["kind"] = "box";
      j["size"] = vec(s.size);
      break;
    case sim_bridge::CollisionShape::Type::Cylinder:
      j["kind"] = "cylinder";
      j["radius"] = s.size.x();
      j["length"] = s.size.z();
      break;
    case sim_bridge::CollisionShape::Type::Sphere:
      j["kind"] = "sphere";
      j["radius"] = s.size.x();
      break;
  }
  j["p"] = vec(s.link_M_shape.p);
  j["q"] = quat(s.link_M_shape.R);
  return j;
}

}  // namespace

RobotScene::RobotScene(const std::string& urdf, const std::vector<std::string>& wrench_names,
                       const std::vector<std::string>& wrench_frames, const std::string& source)
    : model_(dynamics::buildModelFromUrdfString(urdf, source)), data_(model_) {
  for (const auto& link : sim_bridge::readRobotGeometryFromString(urdf, source)) {
    if (link.shapes.empty()) continue;
    const auto frame = model_.frameId(link.name);
    if (!frame) continue;  // a link the model merged away has no frame of its own
    Link l{link.name, *frame, nlohmann::json::array()};
    for (const auto& s : link.shapes) l.shapes.push_back(shapeJson(s));
    links_.push_back(std::move(l));
  }
  if (wrench_names.size() != wrench_frames.size())
    throw std::runtime_error("passid view: " + source + ": " + std::to_string(wrench_names.size()) +
                             " wrench names but " + std::to_string(wrench_frames.size()) +
                             " wrench frames");
  for (std::size_t i = 0; i < wrench_frames.size(); ++i) {
    const auto frame = model_.frameId(wrench_frames[i]);
    if (!frame)
      throw std::runtime_error("passid view: " + source + ": wrench '" + wrench_names[i] +
                               "' is expressed in frame '" + wrench_frames[i] +
                               "', which the URDF lacks");
    wrench_frames_.emplace_back(wrench_names[i], *frame);
  }
  q_ = Eigen::VectorXd::Zero(7 + model_.nj);
  v_ = Eigen::VectorXd::Zero(6 + model_.nj);
}

RobotScene RobotScene::fromDescription(const msg::RobotDescription& d) {
  std::vector<std::string> names, frames;
  for (const auto& n : d.wrench_names()) names.push_back(n.to_string());
  for (const auto& f : d.wrench_frames()) frames.push_back(f.to_string());
  return RobotScene(d.urdf(), names, frames,
                    "robot_description of '" + d.robot_name().to_string() + "'");
}

nlohmann::json RobotScene::modelMessage(const std::string& robot_name) const {
  nlohmann::json links = nlohmann::json::array();
  for (const auto& l : links_) links.push_back({{"name", l.name}, {"shapes", l.shapes}});
  return {{"type", "model"},
          {"robot", robot_name},
          {"links", std::move(links)},
          {"bodies", nlohmann::json::array()}};
}

bool RobotScene::poseMessage(const msg::RobotState& state,
                             const std::optional<Eigen::Vector3d>& hand_target,
                             const std::optional<Eigen::Vector3d>& com, nlohmann::json& out,
                             std::string& why) {
  if (const char* problem = wbc_messages::stateProblem(state)) {
    why = problem;
    return false;
  }
  why = wbc_messages::stateToVectors(state, model_.nj, q_, v_);
  if (!why.empty()) return false;
  dynamics::forwardKinematics(model_, data_, q_);
  dynamics::updateFramePlacements(model_, data_);
  nlohmann::json links = nlohmann::json::array();
  for (const auto& l : links_) {
    const auto& M = data_.oMf[l.frame];
    const Eigen::Quaterniond qr(M.R);
    links.push_back(
        {r5(M.p.x()), r5(M.p.y()), r5(M.p.z()), r5(qr.x()), r5(qr.y()), r5(qr.z()), r5(qr.w())});
  }
  nlohmann::json wrenches = nlohmann::json::array();
  for (std::size_t i = 0; i < wrench_frames_.size() && i < state.n_wrenches(); ++i) {
    const auto& M = data_.oMf[wrench_frames_[i].second];
    const auto w = wbc_messages::wrench(state, static_cast<int>(i));
    wrenches.push_back(
        {{"name", wrench_frames_[i].first}, {"p", vec(M.p)}, {"f", vec(M.R * w.head<3>())}});
  }
  out = {{"type", "pose"},
         {"t", state.t()},
         {"links", std::move(links)},
         {"wrenches", std::move(wrenches)},
         {"hand_target", hand_target ? vec(*hand_target) : nlohmann::json(nullptr)},
         {"com", com ? vec(*com) : nlohmann::json(nullptr)},
         {"fallen", (state.flags() & msg::STATE_FALLEN) != 0},
         {"damping", (state.flags() & msg::STATE_DAMPING) != 0}};
  return true;
}

}  // namespace passid::view
