// Issue #20, bad URDF files: the TALOS URDF with one value broken (a non-finite number, a
// non-positive mass, an inertia with a negative moment or that breaks the triangle
// inequality, a non-finite joint origin, axis or limit) is rejected by the model loader with a
// message naming the file, the link or joint, the field and the value; `passid model inspect`
// on such a file exits non-zero with that message. Legitimate massless links still load.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "integration_util.hpp"
#include "passid/dynamics/urdf_loader.hpp"

namespace {

const std::string kTalos = std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf";
const std::string kPassid = std::string(PASSID_SERVICES_DIR) + "/passid";

std::string slurp(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The TALOS URDF with `from` (which must occur exactly once) replaced by `to`, written to a
/// file of the test's temp dir; returns its path.
std::string mutatedTalos(const std::string& file_name, const std::string& from,
                         const std::string& to) {
  std::string text = slurp(kTalos);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in " << kTalos;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' occurs twice";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "/passid_bad_urdf_" + file_name + ".urdf";
  std::ofstream(path, std::ios::trunc) << text;
  return path;
}

/// Like mutatedTalos, for the first `from` after `anchor` (e.g. a link's or joint's name).
std::string mutatedTalosAfter(const std::string& file_name, const std::string& anchor,
                              const std::string& from, const std::string& to) {
  std::string text = slurp(kTalos);
  const std::size_t a = text.find(anchor);
  EXPECT_NE(a, std::string::npos) << "'" << anchor << "' is not in " << kTalos;
  const std::size_t at = a == std::string::npos ? a : text.find(from, a);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not after '" << anchor << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "/passid_bad_urdf_" + file_name + ".urdf";
  std::ofstream(path, std::ios::trunc) << text;
  return path;
}

/// The message of the ModelError the loader raises on `path` ("" when it loads).
std::string loadError(const std::string& path) {
  try {
    passid::dynamics::buildModelFromUrdfFile(path);
  } catch (const passid::dynamics::ModelError& e) {
    return e.what();
  }
  return "";
}

void expectRejected(const std::string& path, const std::vector<std::string>& parts) {
  const std::string error = loadError(path);
  ASSERT_FALSE(error.empty()) << path << " was accepted";
  EXPECT_NE(error.find(path + ": "), std::string::npos) << "no file named in: " << error;
  for (const auto& part : parts)
    EXPECT_NE(error.find(part), std::string::npos) << "'" << part << "' not in: " << error;
}

// base_link's inertial block in talos.urdf
const std::string kBaseOrigin = "<origin xyz=\"-0.08222 0.00838 -0.07261\"";
const std::string kBaseMass = "<mass value=\"13.53810\"/>";
const std::string kBaseIzz = "izz=\"0.08234500000\"";
const std::string kBaseIxx = "ixx=\"0.06989000000\"";
// leg_left_1_joint
const std::string kLegOrigin = "<origin xyz=\"-0.02 0.085 -0.27105\"";
const std::string kLegLimit =
    "lower=\"-0.349065850399\" upper=\"1.57079632679\" velocity=\"3.87\" effort=\"100\"";

}  // namespace

TEST(BadUrdf, TalosAndItsMasslessFramesLoad) {
  const passid::dynamics::Model m = passid::dynamics::buildModelFromUrdfFile(kTalos);
  EXPECT_EQ(m.nj, 32);
  // a fixed frame with an all-zero <inertial> is massless, like one without <inertial>
  const std::string path =
      mutatedTalos("zero_inertial", "<link name=\"left_tool_link\">",
                   "<link name=\"left_tool_link\"><inertial><mass value=\"0\"/><inertia ixx=\"0\" "
                   "ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>");
  EXPECT_EQ(loadError(path), "");
}

TEST(BadUrdf, InertiaBreakingTheTriangleInequalityIsRejected) {
  // izz 0.3 > ixx + iyy = 0.11: no rigid body has this inertia (accepted and simulated before)
  expectRejected(mutatedTalos("triangle", kBaseIzz, "izz=\"0.30000000000\""),
                 {"link 'base_link'", "triangle inequality", "izz 0.3"});
}

TEST(BadUrdf, InertiaWithANegativeMomentIsRejectedWithItsValues) {
  expectRejected(mutatedTalos("indefinite", kBaseIxx, "ixx=\"-0.06989000000\""),
                 {"link 'base_link'", "is not positive semi-definite", "ixx -0.06989"});
}

TEST(BadUrdf, NanInAnInertialOriginIsNamed) {
  // before: "... and the links fixed to it have no inertia" (urdfdom had dropped the mass)
  expectRejected(mutatedTalos("nan_origin", kBaseOrigin, "<origin xyz=\"-0.08222 nan -0.07261\""),
                 {"link 'base_link'", "inertial/origin xyz=\"-0.08222 nan -0.07261\"",
                  "'nan' is not a finite number"});
}

TEST(BadUrdf, InfiniteMassIsNamed) {
  expectRejected(
      mutatedTalos("inf_mass", kBaseMass, "<mass value=\"inf\"/>"),
      {"link 'base_link'", "inertial/mass value=\"inf\"", "'inf' is not a finite number"});
}

TEST(BadUrdf, ZeroMassWithAnInertiaIsRejected) {
  expectRejected(mutatedTalos("zero_mass", kBaseMass, "<mass value=\"0\"/>"),
                 {"link 'base_link'", "inertial mass 0 is not positive"});
}

TEST(BadUrdf, NegativeMassIsRejected) {
  expectRejected(mutatedTalos("negative_mass", kBaseMass, "<mass value=\"-2.5\"/>"),
                 {"link 'base_link'", "inertial mass -2.5 is not positive"});
}

TEST(BadUrdf, NonFiniteJointOriginAxisAndLimitAreNamed) {
  expectRejected(mutatedTalos("joint_origin", kLegOrigin, "<origin xyz=\"-0.02 0.085 1e999\""),
                 {"joint 'leg_left_1_joint'", "origin xyz=\"-0.02 0.085 1e999\"",
                  "'1e999' is not a finite number"});
  expectRejected(
      mutatedTalos("joint_limit", kLegLimit,
                   "lower=\"-0.349065850399\" upper=\"1.57079632679\" velocity=\"3.87\" "
                   "effort=\"NaN\""),
      {"joint 'leg_left_1_joint'", "limit effort=\"NaN\"", "'NaN' is not a finite number"});
  expectRejected(mutatedTalosAfter("joint_axis", "<joint name=\"leg_left_1_joint\"",
                                   "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 inf\"/>"),
                 {"joint 'leg_left_1_joint'", "axis xyz=\"0 0 inf\"", "'inf' is not a finite"});
}

TEST(BadUrdf, NegativeEffortLimitIsRejected) {
  expectRejected(mutatedTalos("negative_effort", kLegLimit,
                              "lower=\"-0.349065850399\" upper=\"1.57079632679\" velocity=\"3.87\" "
                              "effort=\"-100\""),
                 {"joint 'leg_left_1_joint'", "effort -100 must be >= 0"});
}

TEST(BadUrdf, ModelInspectExitsTwoNamingLinkAndField) {
  const std::string path = mutatedTalos("inspect_triangle", kBaseIzz, "izz=\"0.30000000000\"");
  const passid::itest::Captured r =
      passid::itest::runCaptured(kPassid + " model inspect '" + path + "'");
  const std::string& out = r.output;
  EXPECT_EQ(r.code, 2) << out;  // bad input, as for `passid run`
  EXPECT_NE(out.find(path), std::string::npos) << out;
  EXPECT_NE(out.find("link 'base_link'"), std::string::npos) << out;
  EXPECT_NE(out.find("triangle inequality"), std::string::npos) << out;
  EXPECT_EQ(out.find("total mass"), std::string::npos) << "the model was printed:\n" << out;
}

TEST(BadUrdf, MovingBodyOfAPointMassIsRejected) {
  // a point mass is fine on a fixed frame (TALOS's F/T links) but a moving body needs a
  // positive-definite inertia (leg_left_1_link has no fixed children)
  expectRejected(
      mutatedTalosAfter("point_mass_body", "<link name=\"leg_left_1_link\">",
                        "<inertia ixx=\"0.00384800000\" ixy=\"0.00003200000\" "
                        "ixz=\"-0.00082600000\" iyy=\"0.00599400000\" iyz=\"0.00007800000\" "
                        "izz=\"0.00322200000\"/>",
                        "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>"),
      {"link 'leg_left_1_link' (moved by joint 'leg_left_1_joint')",
       "have an inertia that is not positive definite"});
}
