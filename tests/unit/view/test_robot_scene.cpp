// The page's robot poses against an oracle written here from the URDF alone (urdfdom): each link's
// world pose = parent's * joint origin * rotation about the joint axis by q.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "passid/dynamics/urdf_loader.hpp"
#include "passid/view/robot_scene.hpp"

namespace {

const std::string kUrdf = std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf";

std::string readFile(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Eigen::Isometry3d iso(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

/// World pose of `link` for the base pose `base` and joint angles by joint name.
Eigen::Isometry3d oracle(const urdf::ModelInterface& m, const std::string& link,
                         const Eigen::Isometry3d& base, const std::map<std::string, double>& q) {
  const auto l = m.getLink(link);
  if (!l->parent_joint) return base;
  const auto& j = *l->parent_joint;
  Eigen::Isometry3d T =
      oracle(m, j.parent_link_name, base, q) * iso(j.parent_to_joint_origin_transform);
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    T.rotate(Eigen::AngleAxisd(q.at(j.name), axis.normalized()));
  }
  return T;
}

}  // namespace

TEST(RobotScene, LinkPosesAndContactForcesMatchAForwardKinematicsOfTheUrdf) {
  const std::string urdf = readFile(kUrdf);
  const std::vector<std::string> names = {"left_ankle", "right_wrist"};
  const std::vector<std::string> frames = {"left_sole_link", "wrist_right_ft_link"};
  passid::view::RobotScene scene(urdf, names, frames, kUrdf);
  const auto model = scene.modelMessage("talos");
  ASSERT_GT(model["links"].size(), 40u);
  for (const auto& l : model["links"]) ASSERT_FALSE(l["shapes"].empty()) << l["name"];

  const auto urdf_model = urdf::parseURDF(urdf);
  const auto dyn = passid::dynamics::buildModelFromUrdfString(urdf);  // joint order of the state
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> angle(-0.8, 0.8);
  passid::msg::RobotState s;
  s.t(1.25);
  s.nj(static_cast<unsigned short>(dyn.nj));
  std::map<std::string, double> q;
  for (int i = 0; i < dyn.nj; ++i) {
    s.q()[i] = angle(gen);
    q[dyn.joint_names[i]] = s.q()[i];
  }
  const Eigen::Quaterniond base_q =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()));
  s.base_position().x(0.4);
  s.base_position().y(-1.0);
  s.base_position().z(1.05);
  s.base_orientation().x(base_q.x());
  s.base_orientation().y(base_q.y());
  s.base_orientation().z(base_q.z());
  s.base_orientation().w(base_q.w());
  s.imu_orientation().w(1.0);
  s.n_wrenches(2);
  s.wrench()[0].force().z(100.0);  // along the sole's z
  s.wrench()[1].force().x(-5.0);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = base_q.toRotationMatrix();
  base.translation() = Eigen::Vector3d(0.4, -1.0, 1.05);

  nlohmann::json pose;
  std::string why;
  ASSERT_TRUE(scene.poseMessage(s, Eigen::Vector3d(1, 2, 3), std::nullopt, pose, why)) << why;
  ASSERT_EQ(pose["links"].size(), model["links"].size());
  for (std::size_t i = 0; i < model["links"].size(); ++i) {
    const std::string name = model["links"][i]["name"];
    const auto T = oracle(*urdf_model, name, base, q);
    const auto& p = pose["links"][i];
    const Eigen::Vector3d pos(p[0], p[1], p[2]);
    const Eigen::Quaterniond rot(p[6].get<double>(), p[3].get<double>(), p[4].get<double>(),
                                 p[5].get<double>());
    EXPECT_LT((pos - T.translation()).norm(), 2e-5) << name;  // the message rounds to 1e-5
    EXPECT_LT(rot.angularDistance(Eigen::Quaterniond(T.linear())), 1e-4) << name;
  }
  // the contact forces at their sensors, in the world frame
  const auto sole = oracle(*urdf_model, "left_sole_link", base, q);
  const Eigen::Vector3d f0(pose["wrenches"][0]["f"][0], pose["wrenches"][0]["f"][1],
                           pose["wrenches"][0]["f"][2]);
  EXPECT_LT((f0 - sole.linear() * Eigen::Vector3d(0, 0, 100)).norm(), 1e-4);
  const Eigen::Vector3d p0(pose["wrenches"][0]["p"][0], pose["wrenches"][0]["p"][1],
                           pose["wrenches"][0]["p"][2]);
  EXPECT_LT((p0 - sole.translation()).norm(), 2e-5);
  EXPECT_EQ(pose["wrenches"][1]["name"], "right_wrist");
  EXPECT_EQ(pose["hand_target"][2], 3.0);
  EXPECT_TRUE(pose["com"].is_null());

  // a state that cannot be drawn is said, not drawn
  s.q()[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(scene.poseMessage(s, std::nullopt, std::nullopt, pose, why));
  EXPECT_FALSE(why.empty());
}

TEST(RobotScene, AWrenchFrameTheUrdfLacksIsNamed) {
  try {
    passid::view::RobotScene scene(readFile(kUrdf), {"hand"}, {"no_such_link"}, "test.urdf");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_link'"), std::string::npos) << e.what();
  }
  EXPECT_ANY_THROW(passid::view::RobotScene("<robot", {}, {}, "broken.urdf"));
}
