// The in-process force-contact run: plant -> sensors -> supervisor -> controller -> plant.
#include "passid/planner_bridge/run_inprocess.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "passid/dynamics/urdf_loader.hpp"
#include "passid/planner_bridge/force_contact_supervisor.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/wbc/controller_config.hpp"

namespace passid::planner_bridge {
namespace {

double percentile(std::vector<double> x, double p) {
  if (x.empty()) return 0.0;
  const std::size_t k = std::min(x.size() - 1, static_cast<std::size_t>(p * (x.size() - 1) + 0.5));
  std::nth_element(x.begin(), x.begin() + static_cast<long>(k), x.end());
  return x[k];
}

}  // namespace

void RunSamples::reserve(std::size_t n) {
  for (auto* v : {&t, &force_desired, &force_measured, &force_filtered, &e_tank, &alpha, &beta,
                  &gamma, &base_height, &port_power, &h, &h_dot, &step_time_us})
    v->reserve(n);
  com.reserve(n);
  tool_position.reserve(n);
  status.reserve(n);
}

sim_bridge::PlantConfig scenarioPlantConfig(const Scenario& s) {
  sim_bridge::PlantConfig config = sim_bridge::loadPlantConfig(s.sim_config);
  if (std::filesystem::weakly_canonical(config.robot_yaml) != s.robot_yaml)
    throw ScenarioError(s.file + ": robot: '" + s.robot_yaml + "' is not the robot of " +
                        s.sim_config + " ('" + config.robot_yaml + "')");
  for (std::size_t i = 0; i < s.sim_bodies.size(); ++i)
    config.boxes.push_back(sim_bridge::parseBox(
        YAML::Dump(s.sim_bodies[i]), s.file + ": sim.bodies[" + std::to_string(i) + "]"));
  sim_bridge::validate(config);
  return config;
}

RunResult runInProcess(const Scenario& s) {
  const auto wall0 = std::chrono::steady_clock::now();
  sim_bridge::Plant plant(scenarioPlantConfig(s));
  const dynamics::Model model = dynamics::buildModelFromUrdfFile(plant.config().urdf);
  const Eigen::VectorXd q0 = plant.q();
  auto controller = wbc::buildControllerFromYamlNode(model, s.controller, q0, s.controller_source);
  const int wrist = plant.forceTorqueIndex("left_wrist");
  std::string wrist_frame;
  for (const auto& ft : plant.config().force_torque)
    if (ft.name == "left_wrist") wrist_frame = ft.frame;
  ForceContactSupervisor supervisor(s, *controller, q0, wrist_frame);

  RunResult result;
  RunSummary& sum = result.summary;
  RunSamples& rec = result.samples;
  sum.mode = s.mode;
  const double dt = plant.timeStep();
  const auto n = static_cast<std::size_t>(std::ceil(s.duration / dt)) + 2;
  rec.reserve(n);

  const int nj = model.nj;
  Eigen::VectorXd q(model.nq), v(model.nv);
  double stop_at = s.duration;
  while (plant.time() < stop_at - 0.5 * dt) {
    const double t = plant.time();
    const sim_bridge::SensorReadings& sens = plant.sensors();
    q.head<7>() = plant.q().head<7>();  // base pose: ground truth (no estimator)
    q.tail(nj) = sens.joint_position;
    v.head<6>() = plant.v().head<6>();
    v.tail(nj) = sens.joint_velocity;
    supervisor.update(t, q, v, sens.force_torque[wrist]);
    const wbc::ControllerOutput& out = controller->step(t, q, v);

    rec.t.push_back(t);
    rec.force_desired.push_back(supervisor.desiredNormalForce());
    rec.force_measured.push_back(supervisor.rawContactWrench()[2]);
    rec.force_filtered.push_back(supervisor.contactWrench()[2]);
    rec.e_tank.push_back(out.tank.energy);
    rec.alpha.push_back(out.tank.alpha);
    rec.beta.push_back(out.tank.beta);
    rec.gamma.push_back(out.tank.gamma);
    rec.base_height.push_back(q[2] - plant.config().ground.height);
    rec.port_power.push_back(out.tank.port_power);
    rec.h.push_back(out.tank.h);
    rec.h_dot.push_back(out.tank.h_dot);
    rec.step_time_us.push_back(out.timings.total_us);
    rec.com.push_back(controller->data().com);
    rec.tool_position.push_back(supervisor.toolPlacement().p);
    rec.status.push_back(static_cast<int>(out.status));

    plant.step(out.tau);
    const double height = plant.q()[2] - plant.config().ground.height;
    if (!sum.fell && (plant.fallen() || height < s.monitor.fall_height)) {
      sum.fell = true;
      sum.fall_time = plant.time();
      sum.fall_reason = plant.fallen() ? plant.fallEvent()->reason
                                       : "base height " + std::to_string(height) + " m";
      stop_at = std::min(stop_at, plant.time() + 0.5);
    }
  }

  // Summary.
  sum.cycles = static_cast<int>(rec.size());
  const ScenarioBody& target = s.body(supervisor.info().target_body);
  const double removal = target.remove_at >= 0.0 ? target.remove_at : s.duration;
  auto rms = [&](double level) {
    double acc = 0.0;
    int count = 0;
    for (const ForcePlateau& p : supervisor.info().plateaus) {
      if (std::abs(p.force - level) > 1e-9) continue;
      const double a = p.t_start + s.monitor.force_settle, b = std::min(p.t_end, removal);
      for (std::size_t k = 0; k < rec.size(); ++k)
        if (rec.t[k] >= a && rec.t[k] < b) {
          const double e = rec.force_measured[k] - rec.force_desired[k];
          acc += e * e;
          ++count;
        }
    }
    return count ? std::sqrt(acc / count) : -1.0;
  };
  sum.force_rms_10n = rms(10.0);
  sum.force_rms_30n = rms(30.0);
  const wbc::ContactLossDetector& det = supervisor.detector();
  if (det.lost()) {
    sum.contact_loss_time = det.lostTime();
    sum.contact_loss_detect_delay = det.lostTime() - removal;
    sum.contact_loss_reason = det.reason();
  }
  sum.tank_min = rec.e_tank.empty() ? 0.0 : *std::min_element(rec.e_tank.begin(), rec.e_tank.end());
  sum.tank_max = rec.e_tank.empty() ? 0.0 : *std::max_element(rec.e_tank.begin(), rec.e_tank.end());
  sum.min_base_height = rec.base_height.empty()
                            ? 0.0
                            : *std::min_element(rec.base_height.begin(), rec.base_height.end());
  for (std::size_t k = 0; k < rec.size(); ++k) {
    if (rec.status[k] == static_cast<int>(wbc::StepStatus::Fallback)) ++sum.fallbacks;
    if (rec.status[k] == static_cast<int>(wbc::StepStatus::BadState)) ++sum.bad_states;
    if (rec.status[k] != static_cast<int>(wbc::StepStatus::Ok)) continue;
    const double excess = rec.h_dot[k] - rec.port_power[k];
    sum.worst_passivity_excess = std::max(sum.worst_passivity_excess, excess);
    if (excess > s.monitor.tolerance) ++sum.passivity_violations;
  }
  sum.step_time_median_us = percentile(rec.step_time_us, 0.5);
  sum.step_time_p99_us = percentile(rec.step_time_us, 0.99);
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

void writeCsv(const std::string& path, const RunSamples& r) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "t,force_desired,force_measured,force_filtered,e_tank,alpha,beta,gamma,base_height,port_"
       "power,h,h_dot,"
       "step_time_us,com_x,com_y,com_z,tool_x,tool_y,tool_z,status\n";
  for (std::size_t k = 0; k < r.size(); ++k)
    f << r.t[k] << ',' << r.force_desired[k] << ',' << r.force_measured[k] << ','
      << r.force_filtered[k] << ',' << r.e_tank[k] << ',' << r.alpha[k] << ',' << r.beta[k] << ','
      << r.gamma[k] << ',' << r.base_height[k] << ',' << r.port_power[k] << ',' << r.h[k] << ','
      << r.h_dot[k] << ',' << r.step_time_us[k] << ',' << r.com[k].x() << ',' << r.com[k].y() << ','
      << r.com[k].z() << ',' << r.tool_position[k].x() << ',' << r.tool_position[k].y() << ','
      << r.tool_position[k].z() << ',' << r.status[k] << '\n';
}

std::string describe(const RunSummary& s) {
  std::ostringstream o;
  o << "mode " << s.mode << ", " << s.cycles << " cycles, wall " << s.wall_time_s << " s\n"
    << "fell: "
    << (s.fell ? "yes at " + std::to_string(s.fall_time) + " s (" + s.fall_reason + ")"
               : std::string("no"))
    << ", min base height " << s.min_base_height << " m\n"
    << "force RMS: 10 N plateau " << s.force_rms_10n << " N, 30 N plateau " << s.force_rms_30n
    << " N\n"
    << "contact loss: " << (s.contact_loss_time >= 0.0 ? "detected at " : "not detected")
    << (s.contact_loss_time >= 0.0
            ? std::to_string(s.contact_loss_time) + " s, delay " +
                  std::to_string(s.contact_loss_detect_delay) + " s (" + s.contact_loss_reason + ")"
            : std::string())
    << "\n"
    << "tank: [" << s.tank_min << ", " << s.tank_max << "] J; passivity violations "
    << s.passivity_violations << " (worst excess " << s.worst_passivity_excess << " W)\n"
    << "fallbacks " << s.fallbacks << ", bad states " << s.bad_states << "; step time median "
    << s.step_time_median_us << " us, p99 " << s.step_time_p99_us << " us\n";
  return o.str();
}

}  // namespace passid::planner_bridge
