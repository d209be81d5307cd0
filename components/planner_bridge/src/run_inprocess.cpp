// The in-process force-contact run: plant -> sensors -> supervisor -> controller -> plant.
#include "passid/planner_bridge/run_inprocess.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/passivity_monitor/independent_check.hpp"
#include "passid/planner_bridge/force_contact_supervisor.hpp"
#include "passid/planner_bridge/run_analysis.hpp"
#include "passid/planner_bridge/scenario_controller.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/wbc/controller_config.hpp"

namespace passid::planner_bridge {
namespace {}  // namespace

void RunSamples::reserve(std::size_t n) {
  for (auto* v : {&t, &force_desired, &force_measured, &force_filtered, &e_tank, &alpha, &beta,
                  &gamma, &base_height, &port_power, &h, &h_dot, &step_time_us, &s, &lambda_kp})
    v->reserve(n);
  for (auto* v : {&com, &tool_position, &base_position, &com_reference, &left_foot, &right_foot,
                  &left_foot_ref, &right_foot_ref})
    v->reserve(n);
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

void readControllerState(const sim_bridge::Plant& plant, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const sim_bridge::SensorReadings& sens = plant.sensors();
  const auto nj = sens.joint_position.size();
  q.head<7>() = plant.q().head<7>();
  q.tail(nj) = sens.joint_position;
  v.head<6>() = plant.v().head<6>();
  v.tail(nj) = sens.joint_velocity;
}

RunResult runInProcess(const Scenario& s, const wbc::FaultInjection& fault) {
  const auto wall0 = std::chrono::steady_clock::now();
  sim_bridge::Plant plant(scenarioPlantConfig(s));
  const dynamics::Model model = dynamics::buildModelFromUrdfFile(plant.config().urdf);
  const Eigen::VectorXd q0 = plant.q();
  const int wrist = plant.forceTorqueIndex("left_wrist");
  std::string wrist_frame;
  for (const auto& ft : plant.config().force_torque)
    if (ft.name == "left_wrist") wrist_frame = ft.frame;
  ScenarioController built = buildScenarioController(s, model, q0, wrist_frame);
  wbc::Controller* controller = built.controller.get();
  if (fault.active()) controller->injectFault(fault);
  if (fault.active()) controller->injectFault(fault);
  ForceContactSupervisor& supervisor = *built.supervisor;
  const SoleTracker soles(*controller, supervisor.info());
  const auto* com_task = dynamic_cast<const wbc::ComTask*>(controller->task("com"));

  RunResult result;
  RunSummary& sum = result.summary;
  RunSamples& rec = result.samples;
  sum.mode = s.mode;
  const double dt = plant.timeStep();
  const auto n = static_cast<std::size_t>(std::ceil(s.duration / dt)) + 2;
  rec.reserve(n);

  // The monitor's independent check, fed as the DDS monitor is: the plant's states (joint
  // positions, the torque applied over the last step) and the controller's declared storage.
  passivity_monitor::IndependentCheck independent(256, s.monitor.independent_tolerance);
  std::uint64_t seq = 0;
  auto feedState = [&] {
    const sim_bridge::SensorReadings& sens = plant.sensors();
    independent.addState({seq, plant.time(), static_cast<int>(sens.joint_position.size()),
                          sens.joint_position.data(), sens.joint_torque.data(), true});
  };
  feedState();

  Eigen::VectorXd q(model.nq), v(model.nv);
  std::array<Eigen::Vector3d, 2> sole, sole_ref;
  const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(std::nan(""));
  double stop_at = s.duration;
  while (plant.time() < stop_at - 0.5 * dt) {
    const double t = plant.time();
    readControllerState(plant, q, v);
    supervisor.update(t, q, v, plant.sensors().force_torque[wrist]);
    const wbc::ControllerOutput& out = controller->step(t, q, v);
    independent.addDeclaration({seq, out.tank.h, out.tank.port_power,
                                controller->tank().parameters().e_min, out.tank.storage_initial,
                                0});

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
    rec.s.push_back(out.tank.s);
    rec.lambda_kp.push_back(out.tank.lambda_kp_min_eig);
    rec.step_time_us.push_back(out.timings.total_us);
    rec.com.push_back(controller->data().com);
    rec.tool_position.push_back(supervisor.toolPlacement().p);
    rec.status.push_back(static_cast<int>(out.status));
    rec.base_position.push_back(q.head<3>());
    rec.com_reference.push_back(com_task ? com_task->referencePosition() : nan3);
    soles.read(*controller, sole, sole_ref);
    rec.left_foot.push_back(sole[0]);
    rec.right_foot.push_back(sole[1]);
    rec.left_foot_ref.push_back(sole_ref[0]);
    rec.right_foot_ref.push_back(sole_ref[1]);

    plant.step(out.tau);
    ++seq;
    feedState();
    const double height = plant.q()[2] - plant.config().ground.height;
    if (!sum.fell && (plant.fallen() || height < s.monitor.fall_height)) {
      sum.fell = true;
      sum.fall_time = plant.time();
      sum.fall_reason = plant.fallen() ? plant.fallEvent()->reason
                                       : "base height " + std::to_string(height) + " m";
      stop_at = std::min(stop_at, plant.time() + 0.5);
    }
  }

  RunEvents events;
  events.fell = sum.fell;
  events.fall_time = sum.fall_time;
  events.fall_reason = sum.fall_reason;
  const wbc::ContactLossDetector& det = supervisor.detector();
  if (det.lost()) {
    events.contact_loss_time = det.lostTime();
    events.contact_loss_reason = det.reason();
  }
  result.summary = summarise(s, supervisor.info(), rec, events);
  independent.finish();
  const passivity_monitor::IndependentTotals& it = independent.totals();
  result.summary.independent_checked = static_cast<long long>(it.checked);
  result.summary.independent_violations = static_cast<long long>(it.violations);
  result.summary.independent_margin_min = it.margin_min;
  result.summary.independent_work = it.work;
  result.summary.unchecked_time = it.unchecked_time;
  if (it.violations > 0) result.summary.independent_first_violation = independent.firstViolation().t;
  result.summary.balance_violations = static_cast<long long>(it.balance_violations);
  result.summary.balance_max = it.balance_max;
  result.summary.storage_floor_min = it.storage_floor_min;
  if (it.violations > 0)
    result.summary.independent_first_violation = independent.firstViolation().t;
  result.summary.balance_violations = static_cast<long long>(it.balance_violations);
  result.summary.balance_max = it.balance_max;
  result.summary.storage_floor_min = it.storage_floor_min;
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

void writeCsv(const std::string& path, const RunSamples& r) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "t,force_desired,force_measured,force_filtered,e_tank,alpha,beta,gamma,base_height,port_"
       "power,h,h_dot,"
       "step_time_us,com_x,com_y,com_z,tool_x,tool_y,tool_z,status";
  const char* walk_columns[] = {"base", "com_ref", "lf", "rf", "lf_ref", "rf_ref"};
  for (const char* c : walk_columns) f << ',' << c << "_x," << c << "_y," << c << "_z";
  f << '\n';
  auto at = [](const std::vector<Eigen::Vector3d>& v, std::size_t k) {
    return k < v.size() ? v[k] : Eigen::Vector3d::Constant(std::nan(""));
  };
  for (std::size_t k = 0; k < r.size(); ++k) {
    f << r.t[k] << ',' << r.force_desired[k] << ',' << r.force_measured[k] << ','
      << r.force_filtered[k] << ',' << r.e_tank[k] << ',' << r.alpha[k] << ',' << r.beta[k] << ','
      << r.gamma[k] << ',' << r.base_height[k] << ',' << r.port_power[k] << ',' << r.h[k] << ','
      << r.h_dot[k] << ',' << r.step_time_us[k] << ',' << r.com[k].x() << ',' << r.com[k].y() << ','
      << r.com[k].z() << ',' << r.tool_position[k].x() << ',' << r.tool_position[k].y() << ','
      << r.tool_position[k].z() << ',' << r.status[k];
    for (const auto* v : {&r.base_position, &r.com_reference, &r.left_foot, &r.right_foot,
                          &r.left_foot_ref, &r.right_foot_ref}) {
      const Eigen::Vector3d x = at(*v, k);
      f << ',' << x.x() << ',' << x.y() << ',' << x.z();
    }
    f << '\n';
  }
}

std::string describe(const RunSummary& s) {
  std::ostringstream o;
  o << "mode " << s.mode << ", " << s.cycles << " cycles, wall " << s.wall_time_s << " s\n"
    << "fell: "
    << (s.fell ? "yes at " + std::to_string(s.fall_time) + " s (" + s.fall_reason + ")"
               : std::string("no"))
    << ", min base height " << s.min_base_height << " m\n";
  if (s.walk)
    o << "walk: " << s.steps_planned << " steps planned, base travelled " << s.distance_x
      << " m; CoM tracking RMS " << s.com_rms << " m, feet " << s.feet_rms << " m; beta at 0 for "
      << s.beta_zero_time << " s\n";
  else
    o << "force RMS: 10 N plateau " << s.force_rms_10n << " N, 30 N plateau " << s.force_rms_30n
      << " N\n"
      << "contact loss: " << (s.contact_loss_time >= 0.0 ? "detected at " : "not detected")
      << (s.contact_loss_time >= 0.0 ? std::to_string(s.contact_loss_time) + " s, delay " +
                                           std::to_string(s.contact_loss_detect_delay) + " s (" +
                                           s.contact_loss_reason + ")"
                                     : std::string())
      << "\n";
  o << "passivity, independent: " << s.independent_violations << " violations of "
    << s.independent_checked << " states, margin min " << s.independent_margin_min
    << " J, delivered " << s.independent_work << " J, unchecked " << s.unchecked_time << " s\n"
    << "passivity, balance against the declared storage: " << s.balance_violations
    << " violations, max " << s.balance_max << " J, storage - E_min min " << s.storage_floor_min
    << " J\n"
    << "passivity, balance against the declared storage: " << s.balance_violations
    << " violations, max " << s.balance_max << " J, storage - E_min min " << s.storage_floor_min
    << " J\n"
    << "passivity, consistency: " << s.consistency_violations << " violations (worst excess "
    << s.worst_rate_excess << " W); S min " << s.storage_min << " J, min eig sym(Lambda Kp) "
    << s.lambda_kp_min_eig << "\n"
    << "tank: [" << s.tank_min << ", " << s.tank_max << "] J\n"
    << "fallbacks " << s.fallbacks << ", bad states " << s.bad_states << "; step time median "
    << s.step_time_median_us << " us, p99 " << s.step_time_p99_us << " us\n";
  return o.str();
}

}  // namespace passid::planner_bridge
