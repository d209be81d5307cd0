// YAML -> Controller, with errors that name the file, field and value.
#include "passid/wbc/controller_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/kinematics.hpp"

namespace passid::wbc {
namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw ConfigError(path_ + ": " + field + ": " + what);
  }

  double number(const YAML::Node& node, const std::string& field, double fallback,
                bool required = false) const {
    const YAML::Node n = node[leaf(field)];
    if (!n) {
      if (required) fail(field, "missing");
      return fallback;
    }
    double x;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "'" + YAML::Dump(n) + "' is not a number");
    }
    if (!std::isfinite(x)) fail(field, "value " + YAML::Dump(n) + " is not finite");
    return x;
  }

  double nonNegative(const YAML::Node& node, const std::string& field, double fallback) const {
    const double x = number(node, field, fallback);
    if (x < 0.0) fail(field, "value " + std::to_string(x) + " must be >= 0");
    return x;
  }

  std::string text(const YAML::Node& node, const std::string& field, const std::string& fallback,
                   bool required = false) const {
    const YAML::Node n = node[leaf(field)];
    if (!n) {
      if (required) fail(field, "missing");
      return fallback;
    }
    if (!n.IsScalar()) fail(field, "'" + YAML::Dump(n) + "' is not a single word");
    return n.as<std::string>();
  }

  bool flag(const YAML::Node& node, const std::string& field, bool fallback) const {
    const YAML::Node n = node[leaf(field)];
    if (!n) return fallback;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field, "'" + YAML::Dump(n) + "' is not true/false");
    }
  }

  /// A scalar (broadcast to size) or a list of `size` finite non-negative numbers.
  Eigen::VectorXd gains(const YAML::Node& node, const std::string& field, int size,
                        const Eigen::VectorXd& fallback) const {
    const YAML::Node n = node[leaf(field)];
    if (!n) return fallback;
    Eigen::VectorXd out(size);
    if (n.IsScalar()) {
      out.setConstant(nonNegative(node, field, 0.0));
      return out;
    }
    if (!n.IsSequence() || static_cast<int>(n.size()) != size)
      fail(field, "'" + YAML::Dump(n) + "' is not a number or a list of " + std::to_string(size) +
                      " numbers");
    for (int i = 0; i < size; ++i) {
      double x;
      try {
        x = n[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(field + "[" + std::to_string(i) + "]", "'" + YAML::Dump(n[i]) + "' is not a number");
      }
      if (!std::isfinite(x) || x < 0.0)
        fail(field + "[" + std::to_string(i) + "]",
             "value " + YAML::Dump(n[i]) + " must be finite and >= 0");
      out[i] = x;
    }
    return out;
  }

 private:
  static std::string leaf(const std::string& field) {
    const auto dot = field.rfind('.');
    return dot == std::string::npos ? field : field.substr(dot + 1);
  }
  std::string path_;
};

}  // namespace

std::unique_ptr<Controller> buildControllerFromYaml(const dynamics::Model& model,
                                                    const std::string& path,
                                                    const Eigen::VectorXd& q0) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the controller configuration");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML (" + e.what() + ")");
  }
  return buildControllerFromYamlNode(model, root, q0, path);
}

std::unique_ptr<Controller> buildControllerFromYamlNode(const dynamics::Model& model,
                                                        const YAML::Node& root,
                                                        const Eigen::VectorXd& q0,
                                                        const std::string& path) {
  if (!root.IsMap()) throw ConfigError(path + ": the controller configuration is not a map");
  const Reader r(path);

  ControllerSettings s;
  const std::string mode = r.text(root, "mode", "passive");
  if (mode == "passive")
    s.mode = ControllerMode::Passive;
  else if (mode == "classic")
    s.mode = ControllerMode::Classic;
  else
    r.fail("mode", "'" + mode + "' is not passive or classic");
  const std::string cmode = r.text(root, "contact_mode", "cost");
  if (cmode == "cost")
    s.contact_mode = ContactMode::Cost;
  else if (cmode == "constraint")
    s.contact_mode = ContactMode::Constraint;
  else
    r.fail("contact_mode", "'" + cmode + "' is not cost or constraint");
  s.dt = r.number(root, "dt", s.dt);
  if (!(s.dt > 0.0)) r.fail("dt", "value " + std::to_string(s.dt) + " must be > 0");
  s.force_regularisation = r.nonNegative(root, "force_regularisation", s.force_regularisation);
  s.acceleration_regularisation =
      r.nonNegative(root, "acceleration_regularisation", s.acceleration_regularisation);
  s.fallback_damping = r.nonNegative(root, "fallback_damping", s.fallback_damping);
  s.qp_warm_start = r.flag(root, "qp_warm_start", s.qp_warm_start);
  s.balance_damping = r.number(root, "balance_damping", s.balance_damping);
  if (!(s.balance_damping >= 0.0 && s.balance_damping <= 100.0))
    r.fail("balance_damping", "value " + std::to_string(s.balance_damping) + " must be in [0, 100] 1/s");
  if (const YAML::Node t = root["tank"]) {
    s.tank.e_max = r.number(t, "tank.e_max", s.tank.e_max);
    s.tank.e_min = r.number(t, "tank.e_min", s.tank.e_min);
    s.tank.p_low = r.number(t, "tank.p_low", s.tank.p_low);
    s.tank.e_init = r.number(t, "tank.e_init", s.tank.e_init);
    s.tank.energy_band = r.number(t, "tank.energy_band", s.tank.energy_band);
    s.tank.power_band = r.number(t, "tank.power_band", s.tank.power_band);
    s.tank.reserve = r.number(t, "tank.reserve", s.tank.reserve);
    s.tank.valve_reopen_time = r.number(t, "tank.valve_reopen_time", s.tank.valve_reopen_time);
  }
  if (const std::string why = s.tank.validate(); !why.empty()) throw ConfigError(path + ": " + why);

  auto controller = std::make_unique<Controller>(model, s);
  dynamics::Data data(model);
  dynamics::computeCentroidal(model, data, q0, Eigen::VectorXd::Zero(model.nv));
  dynamics::updateFramePlacements(model, data);

  const YAML::Node contacts = root["contacts"];
  for (std::size_t k = 0; contacts && k < contacts.size(); ++k) {
    const YAML::Node c = contacts[k];
    const std::string f = "contacts[" + std::to_string(k) + "]";
    ContactConfig cc;
    cc.name = r.text(c, f + ".name", "", true);
    if (controller->contact(cc.name)) r.fail(f + ".name", "'" + cc.name + "' names two contacts");
    cc.frame = r.text(c, f + ".frame", "", true);
    if (!model.frameId(cc.frame)) r.fail(f + ".frame", "no frame named '" + cc.frame + "'");
    const YAML::Node verts = c["vertices"];
    if (!verts || !verts.IsSequence() || verts.size() == 0)
      r.fail(f + ".vertices", "needs a list of [x, y, z] points");
    cc.vertices.resize(3, verts.size());
    for (std::size_t i = 0; i < verts.size(); ++i) {
      if (!verts[i].IsSequence() || verts[i].size() != 3)
        r.fail(f + ".vertices[" + std::to_string(i) + "]", "needs 3 numbers");
      for (int j = 0; j < 3; ++j) {
        double x = NAN;
        try {
          x = verts[i][j].as<double>();
        } catch (const YAML::Exception&) {
        }
        if (!std::isfinite(x))
          r.fail(f + ".vertices[" + std::to_string(i) + "]", "value is not a finite number");
        cc.vertices(j, i) = x;
      }
    }
    cc.mu = r.number(c, f + ".mu", cc.mu);
    cc.min_normal_force = r.nonNegative(c, f + ".min_normal_force", cc.min_normal_force);
    cc.max_normal_force = r.nonNegative(c, f + ".max_normal_force", cc.max_normal_force);
    cc.weight = r.nonNegative(c, f + ".weight", cc.weight);
    cc.kp = r.nonNegative(c, f + ".kp", cc.kp);
    cc.kd = r.number(c, f + ".kd", -1.0);
    try {
      controller->addContact(cc);
    } catch (const std::invalid_argument& e) {
      r.fail(f, e.what());
    }
    if (r.flag(c, f + ".active", false)) controller->activateContact(cc.name, q0);
  }

  const YAML::Node tasks = root["tasks"];
  for (std::size_t k = 0; tasks && k < tasks.size(); ++k) {
    const YAML::Node t = tasks[k];
    const std::string f = "tasks[" + std::to_string(k) + "]";
    const std::string name = r.text(t, f + ".name", "", true);
    if (controller->task(name)) r.fail(f + ".name", "'" + name + "' names two tasks");
    const std::string type = r.text(t, f + ".type", "", true);
    MotionTask* task = nullptr;
    if (type == "com") {
      ComTask& c = controller->addComTask(name);
      c.setReference(data.com);
      task = &c;
    } else if (type == "se3") {
      const std::string frame = r.text(t, f + ".frame", "", true);
      if (!model.frameId(frame)) r.fail(f + ".frame", "no frame named '" + frame + "'");
      SE3Task& se3 = controller->addSE3Task(name, frame);
      se3.setReference(data.oMf[*model.frameId(frame)]);
      task = &se3;
    } else if (type == "posture") {
      PostureTask& p = controller->addPostureTask(name);
      p.setReference(q0.tail(model.nj));
      task = &p;
    } else if (type == "angular_momentum") {
      AngularMomentumTask& am = controller->addAngularMomentumTask(name);
      am.setGain(r.nonNegative(t, f + ".kp", 10.0));
      task = &am;
    } else {
      r.fail(f + ".type", "'" + type + "' is not com, se3, posture or angular_momentum");
    }
    const int d = task->fullDim();
    if (type != "angular_momentum") {
      const Eigen::VectorXd kp = r.gains(t, f + ".kp", d, Eigen::VectorXd::Zero(d));
      Eigen::VectorXd kd = r.gains(t, f + ".kd", d, Eigen::VectorXd(2.0 * kp.array().sqrt()));
      task->setGains(kp, kd);
    }
    task->setWeight(r.nonNegative(t, f + ".weight", 1.0));
    if (const YAML::Node m = t["mask"]) {
      const Eigen::VectorXd mask = r.gains(t, f + ".mask", d, Eigen::VectorXd::Ones(d));
      task->setMask(mask.cast<int>());
    }
    controller->setTaskActive(name, r.flag(t, f + ".active", true));
  }

  const YAML::Node forces = root["force_tasks"];
  for (std::size_t k = 0; forces && k < forces.size(); ++k) {
    const YAML::Node t = forces[k];
    const std::string f = "force_tasks[" + std::to_string(k) + "]";
    const std::string name = r.text(t, f + ".name", "", true);
    if (controller->forceTask(name)) r.fail(f + ".name", "'" + name + "' names two force tasks");
    const std::string contact = r.text(t, f + ".contact", "", true);
    if (!controller->contact(contact)) r.fail(f + ".contact", "no contact named '" + contact + "'");
    ForceTask& ft = controller->addForceTask(name, contact);
    ft.setWeight(r.nonNegative(t, f + ".weight", ft.weight()));
    ft.setGains(r.gains(t, f + ".kp", 6, Eigen::VectorXd::Constant(6, 10.0)),
                r.gains(t, f + ".ki", 6, Eigen::VectorXd::Constant(6, 5.0)));
    ft.setWindupLimit(r.nonNegative(t, f + ".windup_limit", 20.0));
    ft.setMask(r.gains(t, f + ".mask", 6, Eigen::VectorXd::Ones(6)));
    controller->setForceTaskActive(name, r.flag(t, f + ".active", false));
  }
  controller->prepare();  // the first step allocates nothing
  return controller;
}

}  // namespace passid::wbc
