// Model building from URDF: structure of TALOS and clear errors for bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "passid/dynamics/urdf_loader.hpp"
#include "test_support.hpp"

namespace passid::dynamics {
namespace {

using testing::talos;

TEST(Model, TalosHasFreeFlyerAnd32RevoluteJoints) {
  const Model& m = talos();
  EXPECT_EQ(m.nj, 32);
  EXPECT_EQ(m.nq, 39);
  EXPECT_EQ(m.nv, 38);
  EXPECT_EQ(m.nbodies(), 33);
  EXPECT_NEAR(m.total_mass, 90.272192, 1e-5);
  EXPECT_EQ(m.body_names[0], "base_link");
  EXPECT_EQ(m.joint_names.front(), "leg_left_1_joint");
  EXPECT_EQ(m.joint_names[12], "torso_1_joint");
  EXPECT_EQ(m.joint_names.back(), "head_2_joint");
  for (int i = 1; i < m.nbodies(); ++i) {
    EXPECT_LT(m.parent[i], i) << "bodies must be in topological order";
    EXPECT_NEAR(m.axis[i].norm(), 1.0, 1e-12);
    EXPECT_GT(m.inertia[i].mass, 0.0);
  }
  EXPECT_EQ(m.effort_limit[m.jointId("leg_left_4_joint").value()], 300.0);
}

TEST(Model, EveryUrdfLinkIsAFrame) {
  const Model& m = talos();
  for (const char* name :
       {"left_sole_link", "right_sole_link", "wrist_left_ft_link", "wrist_left_ft_tool_link",
        "left_tool_tip_link", "base_link", "imu_link"})
    EXPECT_TRUE(m.frameId(name).has_value()) << name;
  EXPECT_FALSE(m.frameId("no_such_link").has_value());
  EXPECT_THROW(m.requireFrame("no_such_link"), ModelError);
  // The sole is 0.107 m below the ankle joint, rigidly attached to the leg_*_6 body.
  const Frame& sole = m.frames[m.requireFrame("left_sole_link")];
  EXPECT_EQ(m.body_names[sole.body], "leg_left_6_link");
  EXPECT_NEAR(sole.placement.p.z(), -0.107, 1e-9);
}

/// The error message of building a model from `urdf`, or "" when it builds.
std::string errorOf(const std::string& urdf) {
  try {
    buildModelFromUrdfString(urdf, "test.urdf");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

const char* kInertial =
    R"(<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";

std::string twoLinks(const std::string& joint_type, bool child_inertia,
                     const std::string& extra = "") {
  return std::string(R"(<robot name="r"><link name="base">)") + kInertial +
         "</link><link name=\"child\">" + (child_inertia ? kInertial : "") +
         "</link><joint name=\"j\" type=\"" + joint_type +
         R"("><parent link="base"/><child link="child"/><axis xyz="0 0 1"/>)" + extra +
         R"(<limit lower="-1" upper="1" effort="10" velocity="1"/></joint></robot>)";
}

TEST(ModelErrors, MissingFileNamesThePath) {
  try {
    buildModelFromUrdfFile("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

TEST(ModelErrors, MalformedXml) {
  EXPECT_NE(errorOf("<robot name='r'><link name='a'>"), "");
  EXPECT_NE(errorOf("not xml at all"), "");
  EXPECT_NE(errorOf("not xml at all").find("test.urdf"), std::string::npos);
}

TEST(ModelErrors, MovingLinkWithoutInertia) {
  EXPECT_EQ(errorOf(twoLinks("revolute", true)), "");
  const std::string e = errorOf(twoLinks("revolute", false));
  EXPECT_NE(e.find("child"), std::string::npos) << e;
  EXPECT_NE(e.find("no inertia"), std::string::npos) << e;
  // A massless link on a fixed joint is merged and is fine.
  EXPECT_EQ(errorOf(twoLinks("fixed", false)), "");
}

TEST(ModelErrors, UnsupportedJointType) {
  const std::string e = errorOf(twoLinks("prismatic", true));
  EXPECT_NE(e.find("unsupported"), std::string::npos) << e;
  EXPECT_NE(e.find("'j'"), std::string::npos) << e;
}

TEST(ModelErrors, InvalidInertia) {
  std::string urdf = twoLinks("revolute", true);
  const std::string bad = R"(<inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="-0.5"/>)";
  urdf.replace(
      urdf.rfind("<inertia "),
      std::string(R"(<inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)").size(),
      bad);
  EXPECT_NE(errorOf(urdf).find("positive semi-definite"), std::string::npos) << errorOf(urdf);
}

TEST(ModelErrors, StateChecks) {
  const Model& m = talos();
  Eigen::VectorXd q = neutralConfiguration(m), v = Eigen::VectorXd::Zero(m.nv);
  EXPECT_EQ(checkState(m, q, v), "");
  EXPECT_NE(checkState(m, q.head(10), v), "");
  EXPECT_NE(checkState(m, q, v.head(3)), "");
  v[7] = std::nan("");
  EXPECT_NE(checkState(m, q, v).find("v[7]"), std::string::npos);
  v[7] = 0.0;
  q[3] = 2.0;
  EXPECT_NE(checkState(m, q, v).find("quaternion"), std::string::npos);
}

}  // namespace
}  // namespace passid::dynamics
