// Runs a scenario in one process: the Bullet plant, the planner's plan and the control cycle,
// recording every cycle into preallocated vectors, and summarises the run.
#pragma once

#include <Eigen/Core>

#include "passid/run_analysis/run_analysis.hpp"
#include "passid/scenario/scenario.hpp"

namespace passid::sim_bridge {
class Plant;
}

namespace passid::inprocess {

/// What the controller reads of the plant: the joint positions and velocities from its sensors,
/// the base pose and twist from its ground truth (no base estimator). q, v sized nq, nv.
void readControllerState(const sim_bridge::Plant& plant, Eigen::VectorXd& q, Eigen::VectorXd& v);

/// Runs the scenario to its duration (or until 0.5 s after a fall). The controller reads the
/// plant's sensors: joint positions/velocities and the left wrist F/T from sensors(), the base
/// pose and twist from the plant's ground truth (no base estimator).
run_analysis::RunResult runInProcess(const scenario::Scenario& scenario);

}  // namespace passid::inprocess
