// The in-process run: the plant, the planner's plan, the control cycle through a plant port.
#include "passid/inprocess/run_inprocess.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "passid/control/control_cycle.hpp"
#include "passid/passivity_monitor/independent_check.hpp"
#include "passid/planning/scenario_plan.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"

namespace passid::inprocess {
namespace {

/// The Bullet plant as the control cycle's port: sensors in, torque out (one plant step).
class InProcessPort : public control::PlantPort {
 public:
  explicit InProcessPort(sim_bridge::Plant& plant) : plant_(plant) {}
  void read(control::PlantState& s) override { readPlantState(plant_, s); }
  void write(const wbc::ControllerOutput& out) override { plant_.step(out.tau); }

 private:
  sim_bridge::Plant& plant_;
};

}  // namespace

void readPlantState(const sim_bridge::Plant& plant, control::PlantState& s) {
  const sim_bridge::SensorReadings& sens = plant.sensors();
  const auto nj = sens.joint_position.size();
  s.t = plant.time();
  s.q.head<7>() = plant.q().head<7>();
  s.q.tail(nj) = sens.joint_position;
  s.v.head<6>() = plant.v().head<6>();
  s.v.tail(nj) = sens.joint_velocity;
  s.imu.orientation = sens.imu_orientation;
  s.imu.angular_velocity = sens.imu_angular_velocity;
  s.imu.linear_acceleration = sens.imu_linear_acceleration;
  s.n_wrenches = static_cast<int>(
      std::min<std::size_t>(sens.force_torque.size(), control::PlantState::kMaxWrenches));
  for (int i = 0; i < s.n_wrenches; ++i)
    s.wrenches[static_cast<std::size_t>(i)] = sens.force_torque[static_cast<std::size_t>(i)];
  s.tau_measured = sens.joint_torque;
  s.has_torque = true;
  s.valid = true;
}

control::RobotDescription describeRobot(const sim_bridge::Plant& plant) {
  control::RobotDescription d;
  std::ifstream urdf(plant.config().urdf);
  std::stringstream text;
  text << urdf.rdbuf();
  d.urdf = text.str();
  d.joint_names = plant.model().joint_names;
  d.initial_q = plant.q();
  for (const auto& ft : plant.config().force_torque) d.force_torque.push_back({ft.name, ft.frame});
  return d;
}

Prepared prepare(const scenario::Scenario& s, sim_bridge::Plant& plant) {
  Prepared p;
  auto cycle = std::make_unique<control::ControlCycle>(s, describeRobot(plant),
                                                       control::ControlCycle::Settings{});
  planning::ScenarioPlan planned = planning::planScenario(s, cycle->model(), plant.q());
  p.script = std::move(planned.info);
  p.tank_design = planned.tank_design;
  cycle->receive(std::move(planned.plan));
  cycle->build(plant.q());
  p.cycle = std::move(cycle);
  return p;
}

run_analysis::RunResult runInProcess(const scenario::Scenario& s,
                                     const wbc::FaultInjection& fault) {
  const auto wall0 = std::chrono::steady_clock::now();
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  Prepared prepared = prepare(s, plant);
  control::ControlCycle& cycle = *prepared.cycle;
  if (fault.active()) cycle.controller().injectFault(fault);
  InProcessPort port(plant);

  run_analysis::RunResult result;
  run_analysis::RunSummary& sum = result.summary;
  run_analysis::RunSamples& rec = result.samples;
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

  control::CycleTelemetry tm;
  double stop_at = s.duration;
  Eigen::Matrix<double, 7, 1> truth_q;
  dynamics::Vector6 truth_v;
  while (plant.time() < stop_at - 0.5 * dt) {
    truth_q = plant.q().head<7>();  // the ground truth of the state the cycle reads
    truth_v = plant.v().head<6>();
    const wbc::ControllerOutput& out = cycle.cycle(port);  // read, update, write (plant step)
    const control::PlantState& st = cycle.state();
    independent.addDeclaration({seq, out.tank.h, out.tank.port_power,
                                cycle.controller().tank().parameters().e_min,
                                out.tank.storage_initial, 0});
    ++seq;
    feedState();
    cycle.telemetry(tm);
    rec.t.push_back(st.t);
    rec.force_desired.push_back(tm.force_desired);
    rec.force_measured.push_back(tm.force_raw);
    rec.force_filtered.push_back(tm.force_measured);
    rec.e_tank.push_back(out.tank.energy);
    rec.alpha.push_back(out.tank.alpha);
    rec.beta.push_back(out.tank.beta);
    rec.gamma.push_back(out.tank.gamma);
    rec.base_height.push_back(truth_q[2] - plant.config().ground.height);
    rec.port_power.push_back(out.tank.port_power);
    rec.h.push_back(out.tank.h);
    rec.h_dot.push_back(out.tank.h_dot);
    rec.s.push_back(out.tank.s);
    rec.s_paper.push_back(out.tank.s_paper);
    rec.contact_residual.push_back(out.contact_residual);
    rec.plan_time.push_back(tm.plan_time);
    rec.lambda_kp.push_back(out.tank.lambda_kp_min_eig);
    rec.step_time_us.push_back(out.timings.total_us);
    rec.com.push_back(tm.com);
    rec.tool_position.push_back(tm.tool_position);
    rec.status.push_back(static_cast<int>(out.status));
    rec.base_position.push_back(truth_q.head<3>());
    run_analysis::addBaseErrors(rec, truth_q, truth_v, tm.base_q, tm.base_v, tm.base_estimated);
    rec.com_reference.push_back(tm.com_reference);
    rec.left_foot.push_back(tm.sole[0]);
    rec.right_foot.push_back(tm.sole[1]);
    rec.left_foot_ref.push_back(tm.sole_reference[0]);
    rec.right_foot_ref.push_back(tm.sole_reference[1]);
    if (cycle.hasEvents()) cycle.takeEvents();  // (the DDS component publishes them)

    const double height = plant.q()[2] - plant.config().ground.height;
    if (!sum.fell && (plant.fallen() || height < s.monitor.fall_height)) {
      sum.fell = true;
      sum.fall_time = plant.time();
      sum.fall_reason = plant.fallen() ? plant.fallEvent()->reason
                                       : "base height " + std::to_string(height) + " m";
      stop_at = std::min(stop_at, plant.time() + 0.5);
    }
  }

  run_analysis::RunEvents events;
  events.fell = sum.fell;
  events.fall_time = sum.fall_time;
  events.fall_reason = sum.fall_reason;
  const wbc::ContactLossDetector& det = cycle.supervisor().detector();
  if (det.lost()) {
    events.contact_loss_time = det.lostTime();
    events.contact_loss_reason = det.reason();
  }
  result.summary = run_analysis::summarise(s, prepared.script, rec, events);
  independent.finish();
  const passivity_monitor::IndependentTotals& it = independent.totals();
  run_analysis::RunSummary& r = result.summary;
  r.independent_checked = static_cast<long long>(it.checked);
  r.independent_violations = static_cast<long long>(it.violations);
  r.independent_margin_min = it.margin_min;
  r.independent_work = it.work;
  r.unchecked_time = it.unchecked_time;
  if (it.violations > 0) r.independent_first_violation = independent.firstViolation().t;
  r.balance_violations = static_cast<long long>(it.balance_violations);
  r.balance_max = it.balance_max;
  r.storage_floor_min = it.storage_floor_min;
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace passid::inprocess
