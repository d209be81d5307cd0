// The in-process force-contact run: plant -> sensors -> supervisor -> controller -> plant.
#include "passid/sim_bridge/scenario_plant_config.hpp"
#include "passid/inprocess/run_inprocess.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/control/force_contact_supervisor.hpp"
#include "passid/run_analysis/run_analysis.hpp"
#include "passid/control/scenario_controller.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/wbc/controller_config.hpp"

namespace passid::inprocess {
void readControllerState(const sim_bridge::Plant& plant, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const sim_bridge::SensorReadings& sens = plant.sensors();
  const auto nj = sens.joint_position.size();
  q.head<7>() = plant.q().head<7>();
  q.tail(nj) = sens.joint_position;
  v.head<6>() = plant.v().head<6>();
  v.tail(nj) = sens.joint_velocity;
}

run_analysis::RunResult runInProcess(const scenario::Scenario& s) {
  const auto wall0 = std::chrono::steady_clock::now();
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  const dynamics::Model model = dynamics::buildModelFromUrdfFile(plant.config().urdf);
  const Eigen::VectorXd q0 = plant.q();
  const int wrist = plant.forceTorqueIndex("left_wrist");
  std::string wrist_frame;
  for (const auto& ft : plant.config().force_torque)
    if (ft.name == "left_wrist") wrist_frame = ft.frame;
  control::ScenarioController built = control::buildScenarioController(s, model, q0, wrist_frame);
  wbc::Controller* controller = built.controller.get();
  control::ForceContactSupervisor& supervisor = *built.supervisor;
  const control::SoleTracker soles(*controller, supervisor.info());
  const auto* com_task = dynamic_cast<const wbc::ComTask*>(controller->task("com"));

  run_analysis::RunResult result;
  run_analysis::RunSummary& sum = result.summary;
  run_analysis::RunSamples& rec = result.samples;
  sum.mode = s.mode;
  const double dt = plant.timeStep();
  const auto n = static_cast<std::size_t>(std::ceil(s.duration / dt)) + 2;
  rec.reserve(n);

  Eigen::VectorXd q(model.nq), v(model.nv);
  std::array<Eigen::Vector3d, 2> sole, sole_ref;
  const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(std::nan(""));
  double stop_at = s.duration;
  while (plant.time() < stop_at - 0.5 * dt) {
    const double t = plant.time();
    readControllerState(plant, q, v);
    supervisor.update(t, q, v, plant.sensors().force_torque[wrist]);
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
    rec.base_position.push_back(q.head<3>());
    rec.com_reference.push_back(com_task ? com_task->referencePosition() : nan3);
    soles.read(*controller, sole, sole_ref);
    rec.left_foot.push_back(sole[0]);
    rec.right_foot.push_back(sole[1]);
    rec.left_foot_ref.push_back(sole_ref[0]);
    rec.right_foot_ref.push_back(sole_ref[1]);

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

  run_analysis::RunEvents events;
  events.fell = sum.fell;
  events.fall_time = sum.fall_time;
  events.fall_reason = sum.fall_reason;
  const wbc::ContactLossDetector& det = supervisor.detector();
  if (det.lost()) {
    events.contact_loss_time = det.lostTime();
    events.contact_loss_reason = det.reason();
  }
  result.summary = run_analysis::summarise(s, supervisor.info(), rec, events);
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace passid::inprocess
