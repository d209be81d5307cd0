// Tests config/robots/talos/: our URDF's figures against the reference, its geometry, the YAML.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

namespace {

namespace fs = std::filesystem;
constexpr double kTol = 1e-6;
constexpr int kNumJoints = 32;

const fs::path kTalosDir = fs::path(PASSID_CONFIG_DIR) / "robots" / "talos";
const fs::path kUrdfPath = kTalosDir / "talos.urdf";
const fs::path kYamlPath = kTalosDir / "talos.yaml";
const fs::path kReferenceUrdf = fs::path(PASSID_REFERENCE_DIR) / "talos_reduced.urdf";

using Mat3 = std::array<std::array<double, 3>, 3>;

urdf::ModelInterfaceSharedPtr Load(const fs::path& path) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path.string());
  if (!model) ADD_FAILURE() << "urdfdom could not parse " << path;
  return model;
}

const urdf::ModelInterfaceSharedPtr& Ours() {
  static const urdf::ModelInterfaceSharedPtr model = Load(kUrdfPath);
  return model;
}

const YAML::Node& Config() {
  static const YAML::Node node = YAML::LoadFile(kYamlPath.string());
  return node;
}

Mat3 ToMatrix(const urdf::Rotation& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

bool Near(double a, double b) {
  return std::abs(a - b) <= kTol;
}
bool Near(const urdf::Vector3& a, const urdf::Vector3& b) {
  return Near(a.x, b.x) && Near(a.y, b.y) && Near(a.z, b.z);
}
bool Near(const urdf::Rotation& a, const urdf::Rotation& b) {
  const Mat3 ma = ToMatrix(a), mb = ToMatrix(b);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!Near(ma[i][j], mb[i][j])) return false;
  return true;
}
bool Near(const urdf::Pose& a, const urdf::Pose& b) {
  return Near(a.position, b.position) && Near(a.rotation, b.rotation);
}
double Norm(const urdf::Vector3& v) {
  return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}
urdf::Vector3 Scaled(const urdf::Vector3& v, double s) {
  return {v.x * s, v.y * s, v.z * s};
}
urdf::Vector3 Add(const urdf::Vector3& a, const urdf::Vector3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
bool IsIdentity(const urdf::Rotation& r) {
  return Near(r, urdf::Rotation());
}

std::string Str(const urdf::Vector3& v) {
  std::ostringstream s;
  s.precision(10);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

double TotalMass(const urdf::ModelInterface& model) {
  double mass = 0.0;
  for (const auto& [name, link] : model.links_)
    if (link->inertial) mass += link->inertial->mass;
  return mass;
}

// Every physical figure of `ref` that `ours` lacks or has differently, one line each.
std::vector<std::string> CompareToReference(const urdf::ModelInterface& ours,
                                            const urdf::ModelInterface& ref) {
  std::vector<std::string> errors;
  auto fail = [&errors](const std::string& what) { errors.push_back(what); };

  if (!Near(TotalMass(ours), TotalMass(ref)))
    fail("total mass " + std::to_string(TotalMass(ours)) + " vs " + std::to_string(TotalMass(ref)));

  for (const auto& [name, rl] : ref.links_) {
    const urdf::LinkConstSharedPtr ol = ours.getLink(name);
    if (!ol) {
      fail("link " + name + " missing");
      continue;
    }
    if (!rl->inertial) {
      if (ol->inertial) fail("link " + name + " has an inertial the reference lacks");
      continue;
    }
    if (!ol->inertial) {
      fail("link " + name + " lacks its inertial");
      continue;
    }
    const urdf::Inertial& a = *ol->inertial;
    const urdf::Inertial& b = *rl->inertial;
    if (!Near(a.mass, b.mass)) fail("link " + name + " mass");
    if (!Near(a.origin, b.origin)) fail("link " + name + " inertial origin");
    const std::array<double, 6> ia{a.ixx, a.ixy, a.ixz, a.iyy, a.iyz, a.izz};
    const std::array<double, 6> ib{b.ixx, b.ixy, b.ixz, b.iyy, b.iyz, b.izz};
    for (int k = 0; k < 6; ++k)
      if (!Near(ia[k], ib[k])) fail("link " + name + " inertia component " + std::to_string(k));
  }

  for (const auto& [name, rj] : ref.joints_) {
    const urdf::JointConstSharedPtr oj = ours.getJoint(name);
    if (!oj) {
      fail("joint " + name + " missing");
      continue;
    }
    if (oj->type != rj->type) fail("joint " + name + " type");
    if (oj->parent_link_name != rj->parent_link_name) fail("joint " + name + " parent link");
    if (oj->child_link_name != rj->child_link_name) fail("joint " + name + " child link");
    if (!Near(oj->parent_to_joint_origin_transform.position,
              rj->parent_to_joint_origin_transform.position))
      fail("joint " + name + " origin xyz " + Str(oj->parent_to_joint_origin_transform.position) +
           " vs " + Str(rj->parent_to_joint_origin_transform.position));
    if (!Near(oj->parent_to_joint_origin_transform.rotation,
              rj->parent_to_joint_origin_transform.rotation))
      fail("joint " + name + " origin rotation");
    if (!Near(oj->axis, rj->axis))
      fail("joint " + name + " axis " + Str(oj->axis) + " vs " + Str(rj->axis));
    // Limits matter for movable joints only (the reference carries leftover ones on fixed joints).
    if (rj->type == urdf::Joint::FIXED) continue;
    if (!rj->limits || !oj->limits) {
      fail("joint " + name + " limits missing");
      continue;
    }
    const urdf::JointLimits& a = *oj->limits;
    const urdf::JointLimits& b = *rj->limits;
    if (!Near(a.lower, b.lower) || !Near(a.upper, b.upper))
      fail("joint " + name + " position limits");
    if (!Near(a.velocity, b.velocity)) fail("joint " + name + " velocity limit");
    if (!Near(a.effort, b.effort)) fail("joint " + name + " effort limit");
  }
  return errors;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// Actuated joints depth-first from the root, children in the alphabetical order of joint names.
std::vector<std::string> TreeJointOrder(const urdf::ModelInterface& model) {
  std::vector<std::string> order;
  std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& link) {
    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::sort(children.begin(), children.end(),
              [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& j : children) {
      if (j->type != urdf::Joint::FIXED) order.push_back(j->name);
      visit(*model.getLink(j->child_link_name));
    }
  };
  visit(*model.getRoot());
  return order;
}

// Position of frame `link` in frame `ancestor` along a chain of fixed joints.
urdf::Pose FixedPlacement(const urdf::ModelInterface& model, const std::string& ancestor,
                          const std::string& link) {
  std::vector<urdf::Pose> chain;
  for (std::string l = link; l != ancestor;) {
    const urdf::LinkConstSharedPtr lk = model.getLink(l);
    if (!lk || !lk->parent_joint) {
      ADD_FAILURE() << ancestor << " is not an ancestor of " << link;
      return {};
    }
    EXPECT_EQ(lk->parent_joint->type, urdf::Joint::FIXED) << lk->parent_joint->name;
    chain.push_back(lk->parent_joint->parent_to_joint_origin_transform);
    l = lk->parent_joint->parent_link_name;
  }
  urdf::Pose pose;  // ancestor to link, composed from the top down
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    pose.position = Add(pose.position, pose.rotation * it->position);
    pose.rotation = pose.rotation * it->rotation;
  }
  return pose;
}

std::vector<std::string> ConfigJoints() {
  std::vector<std::string> names;
  for (const auto& n : Config()["joints"]) names.push_back(n.as<std::string>());
  return names;
}

// ---------------------------------------------------------------------------------------------
// Our URDF on its own.

TEST(TalosUrdf, FreeFloatingBaseAnd32RevoluteJoints) {
  const auto& model = Ours();
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), "talos");
  ASSERT_TRUE(model->getRoot());
  EXPECT_EQ(model->getRoot()->name, "base_link");
  EXPECT_FALSE(model->getRoot()->parent_joint);
  EXPECT_FALSE(model->getLink("world"));
  int revolute = 0;
  for (const auto& [name, joint] : model->joints_) {
    if (joint->type == urdf::Joint::REVOLUTE) {
      ++revolute;
      ASSERT_TRUE(joint->limits) << name;
      EXPECT_LT(joint->limits->lower, joint->limits->upper) << name;
      EXPECT_GT(joint->limits->velocity, 0.0) << name;
      EXPECT_GT(joint->limits->effort, 0.0) << name;
      EXPECT_NEAR(Norm(joint->axis), 1.0, kTol) << name;
    } else {
      EXPECT_EQ(joint->type, urdf::Joint::FIXED) << name;
    }
  }
  EXPECT_EQ(revolute, kNumJoints);
}

TEST(TalosUrdf, NoVisualsNoMeshesOnlyPrimitiveCollisions) {
  const auto& model = Ours();
  ASSERT_TRUE(model);
  int shapes = 0;
  for (const auto& [name, link] : model->links_) {
    EXPECT_TRUE(link->visual_array.empty()) << name << " has a visual";
    EXPECT_FALSE(link->visual) << name << " has a visual";
    for (const auto& c : link->collision_array) {
      ASSERT_TRUE(c->geometry) << name;
      EXPECT_NE(c->geometry->type, urdf::Geometry::MESH) << name << " has a mesh";
      ++shapes;
    }
  }
  EXPECT_GT(shapes, 40);
  // Every body that moves (has mass and is not a massless frame) has some collision shape.
  for (const char* name : {"base_link", "torso_2_link", "head_2_link", "leg_left_3_link",
                           "leg_right_4_link", "arm_left_3_link", "arm_right_5_link",
                           "gripper_left_base_link", "gripper_right_base_link"}) {
    ASSERT_TRUE(model->getLink(name)) << name;
    EXPECT_FALSE(model->getLink(name)->collision_array.empty()) << name;
  }
}

TEST(TalosUrdf, SoleBoxesExactlyCoverTheContactRectangle) {
  const auto& model = Ours();
  ASSERT_TRUE(model);
  for (const char* sole : {"left_sole_link", "right_sole_link"}) {
    SCOPED_TRACE(sole);
    const urdf::LinkConstSharedPtr link = model->getLink(sole);
    ASSERT_TRUE(link);
    ASSERT_EQ(link->collision_array.size(), 1u);
    const urdf::Collision& c = *link->collision_array.front();
    ASSERT_EQ(c.geometry->type, urdf::Geometry::BOX);
    EXPECT_TRUE(IsIdentity(c.origin.rotation));
    const urdf::Vector3& d = static_cast<const urdf::Box&>(*c.geometry).dim;
    const urdf::Vector3& o = c.origin.position;
    EXPECT_NEAR(o.x - d.x / 2, -0.11, kTol);
    EXPECT_NEAR(o.x + d.x / 2, 0.10, kTol);
    EXPECT_NEAR(o.y - d.y / 2, -0.069, kTol);
    EXPECT_NEAR(o.y + d.y / 2, 0.069, kTol);
    EXPECT_NEAR(o.z - d.z / 2, 0.0, kTol);  // bottom face on the sole plane
    EXPECT_GT(d.z, 0.005);                  // some thickness, upward into the foot
    EXPECT_LE(d.z, 0.05);
    // The sole frame sits 0.107 m below the ankle, axes aligned with it.
    const urdf::Pose p = FixedPlacement(*model, link->getParent()->name, sole);
    EXPECT_NEAR(p.position.z, -0.107, kTol);
    EXPECT_TRUE(IsIdentity(p.rotation));
  }
}

TEST(TalosUrdf, LeftToolIsAMasslessCylinderWithItsTipFrameAtTheEnd) {
  const auto& model = Ours();
  ASSERT_TRUE(model);
  const urdf::LinkConstSharedPtr tool = model->getLink("left_tool_link");
  const urdf::LinkConstSharedPtr tip = model->getLink("left_tool_tip_link");
  ASSERT_TRUE(tool);
  ASSERT_TRUE(tip);
  EXPECT_FALSE(tool->inertial);
  EXPECT_FALSE(tip->inertial);
  EXPECT_TRUE(tip->collision_array.empty());
  ASSERT_TRUE(tool->parent_joint);
  EXPECT_EQ(tool->parent_joint->type, urdf::Joint::FIXED);
  EXPECT_EQ(tool->parent_joint->parent_link_name, "gripper_left_base_link");
  ASSERT_TRUE(tip->parent_joint);
  EXPECT_EQ(tip->parent_joint->type, urdf::Joint::FIXED);
  EXPECT_EQ(tip->parent_joint->parent_link_name, "left_tool_link");

  ASSERT_EQ(tool->collision_array.size(), 1u);
  const urdf::Collision& c = *tool->collision_array.front();
  ASSERT_EQ(c.geometry->type, urdf::Geometry::CYLINDER);
  const auto& cyl = static_cast<const urdf::Cylinder&>(*c.geometry);
  EXPECT_NEAR(cyl.radius, 0.02, kTol);
  EXPECT_NEAR(cyl.length, 0.2, kTol);
  // The cylinder's axis is its local z; one end face at the tool frame, the other at the tip.
  const urdf::Vector3 axis = c.origin.rotation * urdf::Vector3(0, 0, 1);
  const urdf::Vector3 half = Scaled(axis, cyl.length / 2);
  const urdf::Vector3 end_a = Add(c.origin.position, half);
  const urdf::Vector3 end_b = Add(c.origin.position, Scaled(half, -1.0));
  const urdf::Pose tip_pose = FixedPlacement(*model, "left_tool_link", "left_tool_tip_link");
  EXPECT_TRUE((Near(end_a, urdf::Vector3()) && Near(end_b, tip_pose.position)) ||
              (Near(end_b, urdf::Vector3()) && Near(end_a, tip_pose.position)))
      << "cylinder ends " << Str(end_a) << " " << Str(end_b) << ", tip " << Str(tip_pose.position);
  EXPECT_NEAR(Norm(tip_pose.position), 0.2, kTol);
}

// ---------------------------------------------------------------------------------------------
// Our URDF against the reference (talos-data's talos_reduced.urdf), when it is present.

class TalosAgainstReference : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kReferenceUrdf))
      GTEST_SKIP() << "reference " << kReferenceUrdf
                   << " not present: the comparison with talos-data's figures is skipped";
    static const urdf::ModelInterfaceSharedPtr ref = Load(kReferenceUrdf);  // parsed once
    ref_ = ref;
    ASSERT_TRUE(ref_);
    ASSERT_TRUE(Ours());
  }
  urdf::ModelInterfaceSharedPtr ref_;
};

TEST_F(TalosAgainstReference, TotalMassIs90_27kg) {
  EXPECT_NEAR(TotalMass(*ref_), 90.272192, kTol);
  EXPECT_NEAR(TotalMass(*Ours()), TotalMass(*ref_), kTol);
}

TEST_F(TalosAgainstReference, SameRevoluteJoints) {
  std::set<std::string> ours, ref;
  for (const auto& [n, j] : Ours()->joints_)
    if (j->type != urdf::Joint::FIXED) ours.insert(n);
  for (const auto& [n, j] : ref_->joints_)
    if (j->type != urdf::Joint::FIXED) ref.insert(n);
  EXPECT_EQ(ours, ref);
  EXPECT_EQ(ref.size(), static_cast<size_t>(kNumJoints));
}

TEST_F(TalosAgainstReference, EveryLinkAndJointFigureMatches) {
  const std::vector<std::string> errors = CompareToReference(*Ours(), *ref_);
  EXPECT_TRUE(errors.empty()) << errors.size() << " mismatches:\n" << Join(errors);
  // Only the tool links and joints are ours on top of the reference's.
  std::set<std::string> extra_links, extra_joints;
  for (const auto& [n, l] : Ours()->links_)
    if (!ref_->getLink(n)) extra_links.insert(n);
  for (const auto& [n, j] : Ours()->joints_)
    if (!ref_->getJoint(n)) extra_joints.insert(n);
  EXPECT_EQ(extra_links, (std::set<std::string>{"left_tool_link", "left_tool_tip_link"}));
  EXPECT_EQ(extra_joints, (std::set<std::string>{"left_tool_joint", "left_tool_tip_joint"}));
}

// The comparison itself must be able to fail: perturb a freshly parsed copy of the reference.
TEST_F(TalosAgainstReference, ComparisonDetectsPerturbations) {
  EXPECT_TRUE(CompareToReference(*ref_, *ref_).empty());
  const auto count = [&](const std::function<void(urdf::ModelInterface&)>& perturb) {
    urdf::ModelInterfaceSharedPtr copy = Load(kReferenceUrdf);
    perturb(*copy);
    return CompareToReference(*copy, *ref_).size();
  };
  EXPECT_GE(count([](auto& m) { m.links_.at("leg_left_3_link")->inertial->mass += 1e-5; }), 2u);
  EXPECT_EQ(count([](auto& m) { m.links_.at("arm_left_5_link")->inertial->iyz += 2e-6; }), 1u);
  EXPECT_EQ(count([](auto& m) { m.links_.at("base_link")->inertial->origin.position.y += 2e-6; }),
            1u);
  EXPECT_EQ(count([](auto& m) {
              m.joints_.at("leg_right_4_joint")
                  ->parent_to_joint_origin_transform.rotation.setFromRPY(1e-5, 0, 0);
            }),
            1u);
  EXPECT_EQ(count([](auto& m) { m.joints_.at("head_2_joint")->axis = urdf::Vector3(0, 1, 0); }),
            1u);
  EXPECT_EQ(count([](auto& m) { m.joints_.at("torso_1_joint")->limits->effort = 77.0; }), 1u);
  EXPECT_EQ(count([](auto& m) { m.joints_.erase("imu_joint"); }), 1u);
}

// ---------------------------------------------------------------------------------------------
// talos.yaml against our URDF.

TEST(TalosYaml, LoadsWithTheExpectedSections) {
  const YAML::Node& c = Config();
  for (const char* key : {"urdf", "root_link", "nq", "nv", "joints", "frames", "contacts",
                          "half_sitting", "torque_limits"})
    EXPECT_TRUE(c[key]) << "missing key " << key;
  EXPECT_EQ(c["urdf"].as<std::string>(), "talos.urdf");
  EXPECT_EQ(c["root_link"].as<std::string>(), "base_link");
  EXPECT_EQ(c["nq"].as<int>(), 7 + kNumJoints);
  EXPECT_EQ(c["nv"].as<int>(), 6 + kNumJoints);
}

TEST(TalosYaml, JointOrderIsTheUrdfTreeTraversal) {
  ASSERT_TRUE(Ours());
  const std::vector<std::string> tree = TreeJointOrder(*Ours());
  ASSERT_EQ(tree.size(), static_cast<size_t>(kNumJoints));
  EXPECT_EQ(ConfigJoints(), tree);
  // urdfdom itself stores a link's child joints in name order (its joints_ map is sorted).
  for (const auto& [name, link] : Ours()->links_)
    EXPECT_TRUE(std::is_sorted(link->child_joints.begin(), link->child_joints.end(),
                               [](const auto& a, const auto& b) { return a->name < b->name; }))
        << name;
  const std::vector<std::string> expected_head = {"leg_left_1_joint", "leg_left_2_joint",
                                                  "leg_left_3_joint"};
  EXPECT_TRUE(std::equal(expected_head.begin(), expected_head.end(), tree.begin()));
  EXPECT_EQ(tree.back(), "head_2_joint");
}

TEST(TalosYaml, FramesAreLinksOfTheUrdf) {
  ASSERT_TRUE(Ours());
  const YAML::Node frames = Config()["frames"];
  ASSERT_TRUE(frames.IsMap());
  for (const auto& kv : frames)
    EXPECT_TRUE(Ours()->getLink(kv.second.as<std::string>()))
        << kv.first.as<std::string>() << " -> " << kv.second.as<std::string>();
  const std::map<std::string, std::string> expected = {
      {"base", "base_link"},
      {"waist", "base_link"},
      {"left_sole", "left_sole_link"},
      {"right_sole", "right_sole_link"},
      {"left_wrist_ft", "wrist_left_ft_link"},
      {"right_wrist_ft", "wrist_right_ft_link"},
      {"left_wrist_ft_tool", "wrist_left_ft_tool_link"},
      {"right_wrist_ft_tool", "wrist_right_ft_tool_link"},
      {"left_tool_tip", "left_tool_tip_link"}};
  for (const auto& [key, link] : expected) {
    ASSERT_TRUE(frames[key]) << key;
    EXPECT_EQ(frames[key].as<std::string>(), link) << key;
  }
}

TEST(TalosYaml, FootContactMatchesTheSoleBoxes) {
  const YAML::Node feet = Config()["contacts"]["feet"];
  ASSERT_TRUE(feet);
  const YAML::Node v = feet["vertices"];
  ASSERT_TRUE(v.IsSequence());
  ASSERT_EQ(v.size(), 4u);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& p : v) {
    ASSERT_EQ(p.size(), 3u);
    xmin = std::min(xmin, p[0].as<double>());
    xmax = std::max(xmax, p[0].as<double>());
    ymin = std::min(ymin, p[1].as<double>());
    ymax = std::max(ymax, p[1].as<double>());
    EXPECT_NEAR(p[2].as<double>(), 0.0, kTol);
    // Each vertex is a corner of the rectangle.
    EXPECT_TRUE(Near(std::abs(p[1].as<double>()), 0.069));
    EXPECT_TRUE(Near(p[0].as<double>(), -0.11) || Near(p[0].as<double>(), 0.10));
  }
  EXPECT_NEAR(xmin, -0.11, kTol);
  EXPECT_NEAR(xmax, 0.10, kTol);
  EXPECT_NEAR(ymin, -0.069, kTol);
  EXPECT_NEAR(ymax, 0.069, kTol);
  // The same rectangle as the sole collision boxes of the URDF.
  ASSERT_TRUE(Ours());
  for (const auto& frame : feet["frames"]) {
    const urdf::LinkConstSharedPtr sole = Ours()->getLink(frame.as<std::string>());
    ASSERT_TRUE(sole && !sole->collision_array.empty()) << frame.as<std::string>();
    const urdf::Collision& c = *sole->collision_array.front();
    ASSERT_EQ(c.geometry->type, urdf::Geometry::BOX);
    const urdf::Vector3& d = static_cast<const urdf::Box&>(*c.geometry).dim;
    EXPECT_NEAR(c.origin.position.x - d.x / 2, xmin, kTol);
    EXPECT_NEAR(c.origin.position.x + d.x / 2, xmax, kTol);
    EXPECT_NEAR(c.origin.position.y - d.y / 2, ymin, kTol);
    EXPECT_NEAR(c.origin.position.y + d.y / 2, ymax, kTol);
  }
  const double mu = feet["friction_coefficient"].as<double>();
  EXPECT_GT(mu, 0.0);
  EXPECT_LT(mu, 1.5);
  const double fmin = feet["min_normal_force"].as<double>();
  const double fmax = feet["max_normal_force"].as<double>();
  EXPECT_GE(fmin, 0.0);
  EXPECT_GT(fmax, 90.27 * 9.81);  // one foot can carry the whole robot
  const YAML::Node tool = Config()["contacts"]["tool"];
  ASSERT_TRUE(tool);
  EXPECT_EQ(tool["frame"].as<std::string>(), "left_tool_tip_link");
  EXPECT_LT(tool["min_normal_force"].as<double>(), tool["max_normal_force"].as<double>());
}

TEST(TalosYaml, HalfSittingHas32FiniteValuesWithinLimits) {
  ASSERT_TRUE(Ours());
  const YAML::Node hs = Config()["half_sitting"];
  ASSERT_TRUE(hs);
  const YAML::Node pos = hs["base_position"];
  const YAML::Node quat = hs["base_quaternion_xyzw"];
  ASSERT_EQ(pos.size(), 3u);
  ASSERT_EQ(quat.size(), 4u);
  EXPECT_NEAR(pos[0].as<double>(), 0.0, kTol);
  EXPECT_NEAR(pos[1].as<double>(), 0.0, kTol);
  EXPECT_NEAR(pos[2].as<double>(), 1.01927, kTol);
  EXPECT_NEAR(quat[3].as<double>(), 1.0, kTol);  // identity, w last
  double qn = 0.0;
  for (const auto& x : quat) qn += x.as<double>() * x.as<double>();
  EXPECT_NEAR(qn, 1.0, kTol);

  const YAML::Node joints = hs["joints"];
  ASSERT_TRUE(joints.IsMap());
  EXPECT_EQ(joints.size(), static_cast<size_t>(kNumJoints));
  for (const std::string& name : ConfigJoints()) {
    ASSERT_TRUE(joints[name]) << name << " missing from half_sitting";
    const double q = joints[name].as<double>();
    EXPECT_TRUE(std::isfinite(q)) << name;
    const urdf::JointConstSharedPtr j = Ours()->getJoint(name);
    ASSERT_TRUE(j && j->limits) << name;
    EXPECT_GE(q, j->limits->lower - 1e-12) << name;
    EXPECT_LE(q, j->limits->upper + 1e-12) << name;
  }
  // A few values from talos.srdf, so a shuffled table is caught.
  EXPECT_NEAR(joints["leg_left_4_joint"].as<double>(), 0.859395, kTol);
  EXPECT_NEAR(joints["arm_right_1_joint"].as<double>(), -0.25847, kTol);
  EXPECT_NEAR(joints["torso_2_joint"].as<double>(), 0.006761, kTol);
}

TEST(TalosYaml, TorqueLimitsAreTheUrdfEfforts) {
  ASSERT_TRUE(Ours());
  const YAML::Node limits = Config()["torque_limits"];
  ASSERT_TRUE(limits.IsMap());
  EXPECT_EQ(limits.size(), static_cast<size_t>(kNumJoints));
  for (const std::string& name : ConfigJoints()) {
    ASSERT_TRUE(limits[name]) << name;
    const urdf::JointConstSharedPtr j = Ours()->getJoint(name);
    ASSERT_TRUE(j && j->limits) << name;
    EXPECT_NEAR(limits[name].as<double>(), j->limits->effort, kTol) << name;
  }
  EXPECT_NEAR(limits["leg_left_4_joint"].as<double>(), 300.0, kTol);
}

}  // namespace
