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

/// What the controller reads of the plant: the joint positions and velocities from its sensors,
/// the base pose and twist from its ground truth (no base estimator). q, v sized nq, nv.
void readControllerState(const sim_bridge::Plant& plant, Eigen::VectorXd& q, Eigen::VectorXd& v);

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
/// plant's sensors: joint positions/velocities and the left wrist F/T from sensors(), the base
/// pose and twist from the plant's ground truth (no base estimator). The monitor's independent
/// check (passivity_monitor::IndependentCheck) runs on the plant's states and the controller's
/// declared storage, as the DDS monitor does. `fault` is test-only (the mutation tests).
run_analysis::RunResult runInProcess(const scenario::Scenario& scenario,
                                     const wbc::FaultInjection& fault = {});

}  // namespace passid::inprocess
