// Runs a scenario in one process: the Bullet plant, the planner's plan and the control cycle,
// recording every cycle into preallocated vectors, and summarises the run.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "passid/control/control_cycle.hpp"
#include "passid/planning/scripted_timeline.hpp"
#include "passid/planning/tank_design.hpp"
#include "passid/run_analysis/run_analysis.hpp"
#include "passid/scenario/scenario.hpp"

namespace passid::sim_bridge {
class Plant;
}

namespace passid::inprocess {

/// What the plant gives the controller (the fields of RobotState): its clock, the joint
/// encoders, torque sensors, IMU and F/T readings, and the base's ground truth (which the
/// cycle reads only with `state_source: ground_truth`). s.q, s.v sized nq, nv.
void readPlantState(const sim_bridge::Plant& plant, control::PlantState& s);

/// The plant's robot as its robot_description says it (URDF text, joints, initial q, F/T).
control::RobotDescription describeRobot(const sim_bridge::Plant& plant);

/// A control cycle built on `plant` with the scenario's plan (planned from the plant's q), as
/// the planner and the controller component do over DDS.
struct Prepared {
  std::unique_ptr<control::ControlCycle> cycle;
  planning::ScriptInfo script;                      ///< for the analysis
  std::optional<planning::TankDesign> tank_design;  ///< a designed walk's figures
};
Prepared prepare(const scenario::Scenario& scenario, sim_bridge::Plant& plant);

/// Runs the scenario to its duration (or until 0.5 s after a fall). The controller reads the
/// plant's sensors (readPlantState; its base estimated unless `state_source: ground_truth`).
/// The monitor's independent
/// check (passivity_monitor::IndependentCheck) runs on the plant's states and the controller's
/// declared storage, as the DDS monitor does. `fault` is test-only (the mutation tests).
run_analysis::RunResult runInProcess(const scenario::Scenario& scenario,
                                     const wbc::FaultInjection& fault = {});

}  // namespace passid::inprocess
