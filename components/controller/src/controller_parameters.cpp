// Controller parameters: applied between two cycles on the control thread.
#include "passid/controller/controller_parameters.hpp"

#include "passid/controller/controller_component.hpp"

namespace passid::controller {

namespace {
std::vector<double> toStd(const Eigen::VectorXd& x) {
  return std::vector<double>(x.data(), x.data() + x.size());
}
}  // namespace

// The lambdas resolve the controller and its tasks when they run: the component may rebuild
// its controller (a restart in mid-run starts from the state it finds).
void declareControllerParameters(ControllerComponent& c, dds::ParameterServer& server) {
  for (const auto& name : c.task_names_) {
    if (c.controller_->task(name) == nullptr) continue;
    const int n = c.controller_->task(name)->fullDim();
    dds::ParameterSpec kp;
    kp.name = "tasks." + name + ".kp";
    kp.size = n;
    kp.min_value = 0.0;
    kp.max_value = 1e5;
    kp.unit = "1/s^2";
    kp.doc =
        "proportional gains of " + name + " (a passive controller only lowers them at run time)";
    server.declare(
        kp,
        [&c, name](const std::vector<double>& v, const std::string&, std::string& detail) {
          wbc::Controller& ctl = *c.controller_;
          wbc::MotionTask* task = ctl.task(name);
          const Eigen::VectorXd kp_new =
              Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
          // Raising Kp raises the stored task potential S (eq. 12) at once: energy no port
          // supplied. Lowering it only releases storage.
          if (ctl.settings().mode == wbc::ControllerMode::Passive &&
              (kp_new.array() > task->kpFull().array() + 1e-12).any())
            return std::string(
                "raising a Kp in passive mode would create stored energy (eq. 12) the tank has "
                "not paid; lower it, or switch to classic mode");
          task->setGains(kp_new, task->kdFull());
          detail = "applied at once (a decrease releases storage)";
          return std::string();
        },
        [&c, name] { return toStd(c.controller_->task(name)->kpFull()); });
    dds::ParameterSpec kd = kp;
    kd.name = "tasks." + name + ".kd";
    kd.unit = "1/s";
    kd.doc = "derivative gains of " + name + " (damping: any non-negative value keeps passivity)";
    server.declare(
        kd,
        [&c, name](const std::vector<double>& v, const std::string&, std::string& detail) {
          wbc::MotionTask* task = c.controller_->task(name);
          task->setGains(task->kpFull(), Eigen::Map<const Eigen::VectorXd>(
                                             v.data(), static_cast<Eigen::Index>(v.size())));
          detail = "applied at once";
          return std::string();
        },
        [&c, name] { return toStd(c.controller_->task(name)->kdFull()); });
    dds::ParameterSpec w;
    w.name = "tasks." + name + ".weight";
    w.size = 1;
    w.min_value = 0.0;
    w.max_value = 1e6;
    w.doc = "QP weight lambda of " + name + " (Table I)";
    server.declare(
        w,
        [&c, name](const std::vector<double>& v, const std::string&, std::string& detail) {
          wbc::Controller& ctl = *c.controller_;
          wbc::MotionTask* task = ctl.task(name);
          // The weights shape the weighted pseudo-inverse, hence Lambda and S (eq. 12-18).
          if (ctl.settings().mode == wbc::ControllerMode::Passive)
            return std::string(
                "a weight changes Lambda and so the stored energy S (eq. 12-18); refused in "
                "passive mode");
          task->setWeight(v[0]);
          detail = "applied at once";
          return std::string();
        },
        [&c, name] { return std::vector<double>{c.controller_->task(name)->weight()}; });
  }
  auto tank_param = [&](const std::string& key, double lo, double hi, const char* unit,
                        double wbc::TankParameters::*field) {
    dds::ParameterSpec s;
    s.name = "tank." + key;
    s.size = 1;
    s.min_value = lo;
    s.max_value = hi;
    s.unit = unit;
    s.doc = "energy tank " + key + " (Sec. V)";
    server.declare(
        s,
        [&c, field](const std::vector<double>& v, const std::string&, std::string& detail) {
          wbc::Controller& ctl = *c.controller_;
          wbc::TankParameters p = ctl.tank().parameters();
          p.*field = v[0];
          if (const std::string e = p.validate(); !e.empty()) return e;
          if (ctl.tank().energy() > p.e_max || ctl.tank().energy() < p.e_min)
            return std::string("the tank's energy ") + std::to_string(ctl.tank().energy()) +
                   " J would leave [e_min, e_max]";
          ctl.tank().setParameters(p);
          detail = "applied at once";
          return std::string();
        },
        [&c, field] { return std::vector<double>{c.controller_->tank().parameters().*field}; });
  };
  tank_param("e_max", 0.0, 1e4, "J", &wbc::TankParameters::e_max);
  tank_param("e_min", 0.0, 1e4, "J", &wbc::TankParameters::e_min);
  tank_param("p_low", -1e4, 0.0, "W", &wbc::TankParameters::p_low);

  dds::ParameterSpec mode;
  mode.name = "mode";
  mode.text = true;
  mode.size = 0;
  mode.choices = {"passive", "classic"};
  mode.doc = "passive: tank + passivity constraint (eq. 41); classic: eq. 8";
  server.declare(
      mode,
      [&c](const std::vector<double>&, const std::string& text, std::string& detail) {
        c.controller_->setMode(text == "classic" ? wbc::ControllerMode::Classic
                                                 : wbc::ControllerMode::Passive);
        detail = "from the next cycle";
        return std::string();
      },
      {}, [&c] { return std::string(wbc::to_string(c.controller_->settings().mode)); });
}

}  // namespace passid::controller
