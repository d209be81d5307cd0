// Controller parameters: applied between two cycles on the control thread.
#include "passid/controller/controller_parameters.hpp"

#include "passid/controller/controller_component.hpp"
#include "passid/wbc/parameter_ranges.hpp"

namespace passid::controller {

namespace {
std::vector<double> toStd(const Eigen::VectorXd& x) {
  return std::vector<double>(x.data(), x.data() + x.size());
}
}  // namespace

// The lambdas resolve the controller and its tasks when they run: the component may rebuild
// its controller (a restart in mid-run starts from the state it finds).
void declareControllerParameters(ControllerComponent& c, dds::ParameterServer& server) {
  auto vec = [](const std::vector<double>& v) {
    return Eigen::VectorXd(
        Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  // Every gain change goes through the ramps: in passive mode priced against the tank and
  // ramped over gains.ramp_time, in classic mode applied at once. The values reported are the
  // targets (in force once the ramp has ended; Event gain_ramp_done says when).
  for (const auto& name : c.cycle_->taskNames()) {
    if (c.cycle_->controller().task(name) == nullptr) continue;
    const int n = c.cycle_->controller().task(name)->fullDim();
    dds::ParameterSpec kp;
    kp.name = "tasks." + name + ".kp";
    kp.size = n;
    kp.min_value = wbc::ranges::kGain.lo;
    kp.max_value = wbc::ranges::kGain.hi;
    kp.unit = "1/s^2";
    kp.doc = "proportional gains of " + name +
             " (passive: ramped over gains.ramp_time, refused when the tank cannot pay)";
    server.declare(
        kp,
        [&c, name, vec](const std::vector<double>& v, const std::string&, std::string& detail) {
          const Eigen::VectorXd x = vec(v);
          return c.cycle_->ramps().request(name, &x, nullptr, nullptr, detail);
        },
        [&c, name] { return toStd(c.cycle_->ramps().targetKp(name)); });
    dds::ParameterSpec kd = kp;
    kd.name = "tasks." + name + ".kd";
    kd.unit = "1/s";
    kd.doc = "derivative gains of " + name + " (damping; ramped like Kp in passive mode)";
    server.declare(
        kd,
        [&c, name, vec](const std::vector<double>& v, const std::string&, std::string& detail) {
          const Eigen::VectorXd x = vec(v);
          return c.cycle_->ramps().request(name, nullptr, &x, nullptr, detail);
        },
        [&c, name] { return toStd(c.cycle_->ramps().targetKd(name)); });
    dds::ParameterSpec w;
    w.name = "tasks." + name + ".weight";
    w.size = 1;
    w.min_value = wbc::ranges::kWeight.lo;
    w.max_value = wbc::ranges::kWeight.hi;
    w.doc = "QP weight lambda of " + name + " (Table I; changes Lambda and S: ramped, priced)";
    server.declare(
        w,
        [&c, name](const std::vector<double>& v, const std::string&, std::string& detail) {
          const double x = v[0];
          return c.cycle_->ramps().request(name, nullptr, nullptr, &x, detail);
        },
        [&c, name] { return std::vector<double>{c.cycle_->ramps().targetWeight(name)}; });
  }
  dds::ParameterSpec ramp_time;
  ramp_time.name = "gains.ramp_time";
  ramp_time.size = 1;
  ramp_time.min_value = wbc::ranges::kRampTime.lo;
  ramp_time.max_value = wbc::ranges::kRampTime.hi;
  ramp_time.unit = "s";
  ramp_time.doc = "duration of the ramp of a runtime gain change in passive mode (0: at once)";
  server.declare(
      ramp_time,
      [&c](const std::vector<double>& v, const std::string&, std::string& detail) {
        c.cycle_->ramps().settings.time_s = v[0];
        detail = "for the next gain change";
        return std::string();
      },
      [&c] { return std::vector<double>{c.cycle_->ramps().settings.time_s}; });
  dds::ParameterSpec ramp_margin = ramp_time;
  ramp_margin.name = "gains.ramp_margin";
  ramp_margin.min_value = wbc::ranges::kRampMargin.lo;
  ramp_margin.max_value = wbc::ranges::kRampMargin.hi;
  ramp_margin.unit = "J";
  ramp_margin.doc = "gain ramps pause while E_tank - E_min is below this; kept free at acceptance";
  server.declare(
      ramp_margin,
      [&c](const std::vector<double>& v, const std::string&, std::string& detail) {
        c.cycle_->ramps().settings.margin_j = v[0];
        detail = "from the next cycle";
        return std::string();
      },
      [&c] { return std::vector<double>{c.cycle_->ramps().settings.margin_j}; });
  dds::ParameterSpec shape;
  shape.name = "gains.ramp_shape";
  shape.text = true;
  shape.size = 0;
  shape.choices = {"smoothstep", "linear"};
  shape.doc = "profile of a gain ramp: smoothstep 3u^2-2u^3 (zero rate at both ends) or linear";
  server.declare(
      shape,
      [&c](const std::vector<double>&, const std::string& text, std::string& detail) {
        c.cycle_->ramps().settings.smoothstep = text == "smoothstep";
        detail = "from the next cycle";
        return std::string();
      },
      {},
      [&c] {
        return std::string(c.cycle_->ramps().settings.smoothstep ? "smoothstep" : "linear");
      });
  auto tank_param = [&](const std::string& key, wbc::Range range, const char* unit,
                        double wbc::TankParameters::*field) {
    dds::ParameterSpec s;
    s.name = "tank." + key;
    s.size = 1;
    s.min_value = range.lo;
    s.max_value = range.hi;
    s.unit = unit;
    s.doc = "energy tank " + key + " (Sec. V)";
    server.declare(
        s,
        [&c, field](const std::vector<double>& v, const std::string&, std::string& detail) {
          wbc::Controller& ctl = c.cycle_->controller();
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
        [&c, field] {
          return std::vector<double>{c.cycle_->controller().tank().parameters().*field};
        });
  };
  tank_param("e_max", wbc::ranges::kTankEnergy, "J", &wbc::TankParameters::e_max);
  tank_param("e_min", wbc::ranges::kTankEnergy, "J", &wbc::TankParameters::e_min);
  tank_param("p_low", wbc::ranges::kTankPower, "W", &wbc::TankParameters::p_low);

  dds::ParameterSpec mode;
  mode.name = "mode";
  mode.text = true;
  mode.size = 0;
  mode.choices = {"passive", "classic"};
  mode.doc = "passive: tank + passivity constraint (eq. 41); classic: eq. 8";
  server.declare(
      mode,
      [&c](const std::vector<double>&, const std::string& text, std::string& detail) {
        c.cycle_->controller().setMode(text == "classic" ? wbc::ControllerMode::Classic
                                                         : wbc::ControllerMode::Passive);
        detail = "from the next cycle";
        return std::string();
      },
      {}, [&c] { return std::string(wbc::to_string(c.cycle_->controller().settings().mode)); });
}

}  // namespace passid::controller
