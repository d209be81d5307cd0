// The controller file -> Controller, with errors that name the file, field and value.
#include "passid/wbc/controller_config.hpp"

#include <cmath>
#include <filesystem>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/wbc/parameter_ranges.hpp"

namespace passid::wbc {
namespace {

using config::Node;

/// Reads the controller file's values; every error names the file, the field and the value.
class Reader {
 public:
  [[noreturn]] static void fail(const Node& n, const std::string& what) { n.fail(what); }
  static double number(const Node& n, double fallback, bool required = false) {
    if (!n.defined() && required) n.fail("missing");
    return n.number(fallback);
  }
  /// A number within `r` (parameter_ranges.hpp), absent or null: fallback.
  static double within(const Node& n, Range r, double fallback) {
    return n.inRange(r.lo, r.hi, fallback);
  }
  static std::string text(const Node& n, const std::string& fallback, bool required = false) {
    if (!n.defined() && required) n.fail("missing");
    return n.text(fallback);
  }
  static bool flag(const Node& n, bool fallback) { return n.flag(fallback); }

  /// A scalar (broadcast to size) or a list of `size` numbers, each within `r`.
  static Eigen::VectorXd gains(const Node& n, int size, const Eigen::VectorXd& fallback,
                               Range r = ranges::kGain) {
    if (!n.defined()) return fallback;
    Eigen::VectorXd out(size);
    if (n.isScalar()) {
      out.setConstant(within(n, r, 0.0));
      return out;
    }
    if (!n.isList() || static_cast<int>(n.size()) != size)
      n.fail("'" + n.dump() + "' is not a number or a list of " + std::to_string(size) +
             " numbers");
    for (int i = 0; i < size; ++i) out[i] = within(n[static_cast<std::size_t>(i)], r, 0.0);
    return out;
  }
};

}  // namespace

std::unique_ptr<Controller> buildControllerFromYaml(const dynamics::Model& model,
                                                    const std::string& path,
                                                    const Eigen::VectorXd& q0) {
  if (!std::filesystem::is_regular_file(path))
    throw ConfigError(path + ": cannot open the controller configuration");
  return buildControllerFromConfig(model, config::Node::loadFile(path), q0);
}

std::unique_ptr<Controller> buildControllerFromConfig(const dynamics::Model& model,
                                                      const config::Node& root,
                                                      const Eigen::VectorXd& q0) {
  const std::string& path = root.file();
  if (!root.isMap()) throw ConfigError(path + ": the controller configuration is not a map");
  using R = Reader;
  // state_source and estimator are read by the control cycle (components/control)
  root.onlyKeys({"mode", "contact_mode", "port_torque", "dt", "force_regularisation",
                 "acceleration_regularisation", "fallback_damping", "qp_warm_start",
                 "balance_damping", "tank", "contacts", "tasks", "force_tasks", "state_source",
                 "estimator"});

  ControllerSettings s;
  // the words in the order of the enums
  s.mode = static_cast<ControllerMode>(root["mode"].choice({"passive", "classic"}, 0));
  s.contact_mode = static_cast<ContactMode>(root["contact_mode"].choice({"cost", "constraint"}, 0));
  s.port_torque = static_cast<PortTorque>(root["port_torque"].choice({"measured", "commanded"}, 0));
  s.dt = R::number(root["dt"], s.dt);
  if (!(s.dt > 0.0)) root["dt"].fail("value " + root["dt"].dump() + " must be > 0");
  s.force_regularisation =
      R::within(root["force_regularisation"], ranges::kRegularisation, s.force_regularisation);
  s.acceleration_regularisation = R::within(root["acceleration_regularisation"],
                                            ranges::kRegularisation, s.acceleration_regularisation);
  s.fallback_damping =
      R::within(root["fallback_damping"], ranges::kRegularisation, s.fallback_damping);
  s.qp_warm_start = R::flag(root["qp_warm_start"], s.qp_warm_start);
  s.balance_damping = R::number(root["balance_damping"], s.balance_damping);
  // D dt <= 0.5: the sampled decay xdot_{k+1} = (1 - D dt) xdot_k stays monotone and well damped.
  if (!(s.balance_damping >= 0.0 && s.balance_damping * s.dt <= 0.5))
    root["balance_damping"].fail("value " + root["balance_damping"].dump() + " must be in [0, " +
                                 std::to_string(0.5 / s.dt) + "] 1/s (D dt <= 0.5)");
  if (const Node t = root["tank"]; t.defined()) {
    if (!t.isMap()) t.fail("'" + t.dump() + "' is not a map");
    t.onlyKeys({"e_max", "e_min", "p_low", "e_init", "energy_band", "power_band", "reserve",
                "valve_reopen_time", "power_limit"});
    s.tank.e_max = R::within(t["e_max"], ranges::kTankEnergy, s.tank.e_max);
    s.tank.e_min = R::within(t["e_min"], ranges::kTankEnergy, s.tank.e_min);
    s.tank.p_low = R::within(t["p_low"], ranges::kTankPower, s.tank.p_low);
    s.tank.e_init = R::within(t["e_init"], ranges::kTankEnergy, s.tank.e_init);
    s.tank.energy_band = R::within(t["energy_band"], ranges::kTankBand, s.tank.energy_band);
    s.tank.power_band = R::within(t["power_band"], ranges::kTankBand, s.tank.power_band);
    s.tank.reserve = R::within(t["reserve"], ranges::kTankEnergy, s.tank.reserve);
    s.tank.valve_reopen_time =
        R::within(t["valve_reopen_time"], ranges::kRampTime, s.tank.valve_reopen_time);
    s.tank.power_limit = static_cast<PowerLimit>(
        t["power_limit"].choice({"constant", "reference"}, static_cast<int>(s.tank.power_limit)));
  }
  if (const std::string why = s.tank.validate(); !why.empty()) {
    // "tank.<key> = ...": named with the source of the value the message starts with
    const std::size_t end = why.find(' ');
    const std::string key = why.rfind("tank.", 0) == 0 ? why.substr(5, end - 5) : "";
    throw ConfigError(root["tank"][key].source() + ": " + why);
  }

  auto controller = std::make_unique<Controller>(model, s);
  dynamics::Data data(model);
  dynamics::computeCentroidal(model, data, q0, Eigen::VectorXd::Zero(model.nv));
  dynamics::updateFramePlacements(model, data);

  const Node contacts = root["contacts"];
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Node c = contacts[k];
    c.onlyKeys({"name", "frame", "vertices", "mu", "min_normal_force", "max_normal_force", "weight",
                "kp", "kd", "active"});
    ContactConfig cc;
    cc.name = R::text(c["name"], "", true);
    if (controller->contact(cc.name)) c["name"].fail("'" + cc.name + "' names two contacts");
    cc.frame = R::text(c["frame"], "", true);
    if (!model.frameId(cc.frame)) c["frame"].fail("no frame named '" + cc.frame + "'");
    const Node verts = c["vertices"];
    if (!verts.isList() || verts.size() == 0) verts.fail("needs a list of [x, y, z] points");
    cc.vertices.resize(3, static_cast<Eigen::Index>(verts.size()));
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const Node v = verts[i];
      if (!v.isList() || v.size() != 3) v.fail("needs 3 numbers");
      for (std::size_t j = 0; j < 3; ++j) {
        if (!v[j].isScalar()) v.fail("value is not a finite number");
        cc.vertices(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = v[j].number();
      }
    }
    cc.mu = R::within(c["mu"], ranges::kFriction, cc.mu);
    cc.min_normal_force = R::within(c["min_normal_force"], ranges::kForce, cc.min_normal_force);
    cc.max_normal_force = R::within(c["max_normal_force"], ranges::kForce, cc.max_normal_force);
    cc.weight = R::within(c["weight"], ranges::kWeight, cc.weight);
    cc.kp = R::within(c["kp"], ranges::kGain, cc.kp);
    cc.kd = c["kd"].isNull() ? -1.0 : R::within(c["kd"], ranges::kGain, 0.0);  // -1: 2 sqrt(kp)
    try {
      controller->addContact(cc);
    } catch (const std::invalid_argument& e) {
      c.fail(e.what());
    }
    if (R::flag(c["active"], false)) controller->activateContact(cc.name, q0);
  }

  const Node tasks = root["tasks"];
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const Node t = tasks[k];
    t.onlyKeys({"name", "type", "frame", "kp", "kd", "weight", "mask", "active"});
    const std::string name = R::text(t["name"], "", true);
    if (controller->task(name)) t["name"].fail("'" + name + "' names two tasks");
    const std::string type = R::text(t["type"], "", true);
    MotionTask* task = nullptr;
    if (type == "com") {
      ComTask& c = controller->addComTask(name);
      c.setReference(data.com);
      task = &c;
    } else if (type == "se3") {
      const std::string frame = R::text(t["frame"], "", true);
      if (!model.frameId(frame)) t["frame"].fail("no frame named '" + frame + "'");
      SE3Task& se3 = controller->addSE3Task(name, frame);
      se3.setReference(data.oMf[*model.frameId(frame)]);
      task = &se3;
    } else if (type == "posture") {
      PostureTask& p = controller->addPostureTask(name);
      p.setReference(q0.tail(model.nj));
      task = &p;
    } else if (type == "angular_momentum") {
      AngularMomentumTask& am = controller->addAngularMomentumTask(name);
      am.setGain(R::within(t["kp"], ranges::kGain, 10.0));
      task = &am;
    } else {
      t["type"].fail("'" + type + "' is not com, se3, posture or angular_momentum");
    }
    const int d = task->fullDim();
    if (type != "angular_momentum") {
      const Eigen::VectorXd kp = R::gains(t["kp"], d, Eigen::VectorXd::Zero(d));
      Eigen::VectorXd kd = R::gains(t["kd"], d, Eigen::VectorXd(2.0 * kp.array().sqrt()));
      task->setGains(kp, kd);
    }
    task->setWeight(R::within(t["weight"], ranges::kWeight, 1.0));
    if (t["mask"].defined()) {
      const Eigen::VectorXd mask = R::gains(t["mask"], d, Eigen::VectorXd::Ones(d), {0.0, 1.0});
      task->setMask(mask.cast<int>());
    }
    controller->setTaskActive(name, R::flag(t["active"], true));
  }

  const Node forces = root["force_tasks"];
  for (std::size_t k = 0; k < forces.size(); ++k) {
    const Node t = forces[k];
    t.onlyKeys({"name", "contact", "weight", "kp", "ki", "windup_limit", "mask", "active"});
    const std::string name = R::text(t["name"], "", true);
    if (controller->forceTask(name)) t["name"].fail("'" + name + "' names two force tasks");
    const std::string contact = R::text(t["contact"], "", true);
    if (!controller->contact(contact)) t["contact"].fail("no contact named '" + contact + "'");
    ForceTask& ft = controller->addForceTask(name, contact);
    ft.setWeight(R::within(t["weight"], ranges::kWeight, ft.weight()));
    ft.setGains(R::gains(t["kp"], 6, Eigen::VectorXd::Constant(6, 10.0)),
                R::gains(t["ki"], 6, Eigen::VectorXd::Constant(6, 5.0)));
    ft.setWindupLimit(R::within(t["windup_limit"], ranges::kForce, 20.0));
    ft.setMask(R::gains(t["mask"], 6, Eigen::VectorXd::Ones(6), {0.0, 1.0}));
    controller->setForceTaskActive(name, R::flag(t["active"], false));
  }
  controller->prepare();  // the first step allocates nothing
  return controller;
}

}  // namespace passid::wbc
