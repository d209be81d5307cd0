// `passid model inspect|eval` as a process: its output agrees with the library, bad input fails.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"

namespace {

struct ProcessResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

ProcessResult run(const std::string& args) {
  const std::string cmd = std::string(PASSID_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof(buf), pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

const std::string kTalos = std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf";

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("passid_cli_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string halfSittingState(const std::string& extra = "") {
  std::string q = "[0, 0, 1.01927, 0, 0, 0, 1";
  for (int j = 0; j < 32; ++j) q += ", 0.1";
  return "{\"q\": " + q + "]" + extra + "}";
}

TEST(Cli, InspectPrintsDofMassJointsAndFrames) {
  const ProcessResult r = run("model inspect " + kTalos);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("nv = 38"), std::string::npos);
  EXPECT_NE(r.output.find("32 revolute joints"), std::string::npos);
  EXPECT_NE(r.output.find("total mass 90.2722 kg"), std::string::npos);
  EXPECT_NE(r.output.find("leg_left_4_joint"), std::string::npos);
  EXPECT_NE(r.output.find("left_sole_link"), std::string::npos);
}

TEST(Cli, EvalMatchesTheLibrary) {
  const std::string state = writeTemp(
      "state.json", halfSittingState(", \"frames\": [\"left_sole_link\", \"left_tool_tip_link\"], "
                                     "\"reference_frame\": \"local_world_aligned\""));
  const ProcessResult r = run("model eval " + kTalos + " --state " + state);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json out = nlohmann::json::parse(r.output);

  using namespace passid::dynamics;
  const Model m = buildModelFromUrdfFile(kTalos);
  Data d(m);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(m.nq, 0.1);
  q.head<7>() << 0, 0, 1.01927, 0, 0, 0, 1;
  computeCycleTerms(m, d, q, Eigen::VectorXd::Zero(m.nv));
  ASSERT_EQ(out["M"].size(), 38u);
  for (int r_ = 0; r_ < m.nv; ++r_)
    for (int c = 0; c < m.nv; ++c) EXPECT_NEAR(out["M"][r_][c].get<double>(), d.M(r_, c), 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(out["com"][k].get<double>(), d.com[k], 1e-12);
  EXPECT_EQ(out["Ag"].size(), 6u);
  EXPECT_EQ(out["Jcom"].size(), 3u);
  const int sole = m.requireFrame("left_sole_link");
  Matrix6X J(6, m.nv);
  frameJacobian(m, d, sole, ReferenceFrame::LocalWorldAligned, J);
  const auto& jf = out["frames"]["left_sole_link"]["jacobian"];
  for (int r_ = 0; r_ < 6; ++r_)
    for (int c = 0; c < m.nv; ++c) EXPECT_NEAR(jf[r_][c].get<double>(), J(r_, c), 1e-12);
  EXPECT_NEAR(out["frames"]["left_sole_link"]["placement"]["translation"][2].get<double>(),
              d.oMf[sole].p.z(), 1e-12);
  EXPECT_TRUE(out["frames"].contains("left_tool_tip_link"));
}

void expectFailure(const std::string& args, const std::string& message) {
  const ProcessResult r = run(args);
  EXPECT_NE(r.exit_code, 0) << args;
  EXPECT_NE(r.output.find(message), std::string::npos)
      << "'" << message << "' not in: " << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
}

TEST(Cli, BadInputGivesAClearErrorAndNonZeroExit) {
  expectFailure("model inspect /nonexistent/talos.urdf", "/nonexistent/talos.urdf: cannot open");
  const std::string malformed = writeTemp("malformed.urdf", "<robot name='r'><link name='a'>");
  expectFailure("model inspect " + malformed, "not a valid URDF");
  const std::string inertia =
      "<inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' "
      "izz='1'/></inertial>";
  const std::string massless = writeTemp(
      "massless.urdf", "<robot name='r'><link name='base'>" + inertia +
                           "</link><link name='arm'/><joint name='j' type='revolute'><parent "
                           "link='base'/><child link='arm'/><axis xyz='0 0 1'/><limit lower='-1' "
                           "upper='1' effort='1' velocity='1'/></joint></robot>");
  expectFailure("model inspect " + massless, "link 'arm'");
  const std::string prismatic = writeTemp(
      "prismatic.urdf",
      "<robot name='r'><link name='base'>" + inertia + "</link><link name='arm'>" + inertia +
          "</link><joint name='slide' type='prismatic'><parent link='base'/><child "
          "link='arm'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' "
          "velocity='1'/></joint></robot>");
  expectFailure("model inspect " + prismatic, "unsupported type");
  expectFailure("model eval " + kTalos + " --state '{\"q\": [1, 2, 3]}'",
                "'q' has 3 entries, expected 39");
  std::string nan_state = halfSittingState();
  nan_state.replace(nan_state.find("0.1"), 3, "\"nan\"");
  expectFailure("model eval " + kTalos + " --state '" + nan_state + "'", "is not a finite number");
  expectFailure("model eval " + kTalos + " --state '{\"q\": '", "not valid JSON");
  expectFailure("model eval " + kTalos + " --state /nonexistent/state.json",
                "cannot open the state file");
  expectFailure(
      "model eval " + kTalos + " --state '" + halfSittingState(", \"frames\": [\"nope\"]") + "'",
      "no frame named \"nope\"");
}

}  // namespace
