// `passid model inspect|eval`.
#include "passid/cli/model_command.hpp"

#include <iomanip>
#include <iostream>

#include "passid/cli/json_io.hpp"
#include "passid/config/paths.hpp"
#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/rnea.hpp"
#include "passid/dynamics/urdf_loader.hpp"

namespace passid::cli {
namespace {

using namespace passid::dynamics;

void inspect(const std::string& urdf) {
  const Model m = buildModelFromUrdfFile(urdf);
  std::cout << "model " << m.name << " (" << urdf << ")\n"
            << "  configuration nq = " << m.nq << ", velocity nv = " << m.nv << " (free-flyer 6 + "
            << m.nj << " revolute joints)\n"
            << std::fixed << std::setprecision(4) << "  total mass " << m.total_mass << " kg\n"
            << "  joints (q index, name, axis, position limits rad, velocity rad/s, effort N.m):\n";
  for (int j = 0; j < m.nj; ++j) {
    const Vector3& k = m.axis[j + 1];
    std::cout << "    q[" << std::setw(2) << Model::idx_q(j + 1) << "] " << std::left
              << std::setw(22) << m.joint_names[j] << std::right << " axis ("
              << std::setprecision(0) << k.x() << "," << k.y() << "," << k.z() << ")"
              << std::setprecision(4) << "  [" << std::setw(8) << m.lower_position[j] << ", "
              << std::setw(8) << m.upper_position[j] << "]  " << std::setw(7) << m.velocity_limit[j]
              << "  " << std::setw(8) << m.effort_limit[j] << "\n";
  }
  std::cout << "  frames (" << m.frames.size() << ", name on body):\n";
  for (const Frame& f : m.frames)
    std::cout << "    " << std::left << std::setw(32) << f.name << std::right << " on "
              << m.body_names[f.body] << "\n";
}

ReferenceFrame parseReferenceFrame(const std::string& name) {
  if (name == "local") return ReferenceFrame::Local;
  if (name == "world") return ReferenceFrame::World;
  if (name == "local_world_aligned") return ReferenceFrame::LocalWorldAligned;
  throw InputError("--state: reference_frame '" + name +
                   "' is not one of local, world, local_world_aligned");
}

void eval(const std::string& urdf, const std::string& state_arg) {
  const Model m = buildModelFromUrdfFile(urdf);
  const nlohmann::json state = readJsonArgument(state_arg);
  if (!state.is_object()) throw InputError("--state: expected a JSON object with q, v, frames");
  const Eigen::VectorXd q = vectorField(state, "q", m.nq, "--state");
  const Eigen::VectorXd v =
      state.contains("v") ? vectorField(state, "v", m.nv, "--state") : Eigen::VectorXd::Zero(m.nv);
  if (const std::string why = checkState(m, q, v); !why.empty())
    throw InputError("--state: " + why);
  const ReferenceFrame rf =
      parseReferenceFrame(state.value("reference_frame", std::string("local")));

  Data d(m);
  const Eigen::VectorXd g = computeGeneralizedGravity(m, d, q);
  computeCycleTerms(m, d, q, v);
  nlohmann::json out = {{"model", m.name},
                        {"nq", m.nq},
                        {"nv", m.nv},
                        {"M", matrixToJson(d.M)},
                        {"h", vectorToJson(d.nle)},
                        {"g", vectorToJson(g)},
                        {"com", vectorToJson(d.com)},
                        {"com_velocity", vectorToJson(d.vcom)},
                        {"Jcom", matrixToJson(d.Jcom)},
                        {"Ag", matrixToJson(d.Ag)},
                        {"hg", vectorToJson(d.hg)},
                        {"dAg_v", vectorToJson(d.dAg_v)}};

  nlohmann::json frames = nlohmann::json::object();
  Matrix6X J(6, m.nv);
  if (state.contains("frames")) {
    if (!state["frames"].is_array())
      throw InputError("--state: 'frames' must be an array of names");
    for (const nlohmann::json& name : state["frames"]) {
      if (!name.is_string())
        throw InputError("--state: frame name " + name.dump() + " is not a string");
      const auto id = m.frameId(name.get<std::string>());
      if (!id) throw InputError("--state: the model has no frame named " + name.dump());
      frameJacobian(m, d, *id, rf, J);
      frames[name.get<std::string>()] = {
          {"placement", placementToJson(framePlacement(m, d, *id))},
          {"jacobian", matrixToJson(J)},
          {"drift", vectorToJson(frameDrift(m, d, *id, rf).toVector())}};
    }
  }
  out["reference_frame"] = state.value("reference_frame", std::string("local"));
  out["frames"] = frames;
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void addModelCommand(CLI::App& app) {
  CLI::App* model = app.add_subcommand("model", "Inspect a robot model or evaluate its dynamics");
  model->require_subcommand(1);

  CLI::App* ins = model->add_subcommand("inspect", "Print DoF, mass, joints with limits, frames");
  // default: the TALOS model of the config/ in use (installed or the source tree's)
  auto urdf_inspect =
      std::make_shared<std::string>(config::configDir() + "/robots/talos/talos.urdf");
  ins->add_option("urdf", *urdf_inspect, "URDF file")->capture_default_str();
  ins->callback([urdf_inspect] { inspect(*urdf_inspect); });

  CLI::App* ev = model->add_subcommand(
      "eval", "Print M, h, g, CoM, Jcom, Ag and frame placements/Jacobians as JSON");
  auto urdf_eval = std::make_shared<std::string>();
  auto state = std::make_shared<std::string>();
  ev->add_option("urdf", *urdf_eval, "URDF file")->required();
  ev->add_option("--state", *state,
                 "state as inline JSON or a file: {\"q\": [nq], \"v\": [nv], \"frames\": [names], "
                 "\"reference_frame\": \"local|world|local_world_aligned\"}")
      ->required();
  ev->callback([urdf_eval, state] { eval(*urdf_eval, *state); });
}

}  // namespace passid::cli
