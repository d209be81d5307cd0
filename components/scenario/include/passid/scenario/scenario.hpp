// Loads a scenario file (config/scenarios/*.yaml) with `key.path=value` overrides applied first.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "passid/config/error.hpp"
#include "passid/config/monitor_section.hpp"
#include "passid/config/node.hpp"
#include "passid/scenario/walk_settings.hpp"
#include "passid/wbc/contact_loss_detector.hpp"

namespace passid::scenario {

/// A bad scenario: config::ConfigError, its message naming the file, the field and the value.
using ScenarioError = config::ConfigError;

/// A box of the scenario's world (sim.bodies), as far as the planner needs it.
struct ScenarioBody {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      ///< full sizes [m]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centre [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double remove_at = -1.0;  ///< [s], < 0 when never removed
  /// Centre and outward unit normal of the face whose normal is closest to world +z.
  Eigen::Vector3d topCentre() const;
  Eigen::Vector3d topNormal() const;
};

/// What the scenario's consumer does once the contact loss is detected.
struct LossResponse {
  double release_duration = 0.1;  ///< [s] normal-force ramp of the released contact
  bool hold_hand = true;          ///< re-activate the hand motion task where the hand is
};

/// The plan's time against the controller's (controller.pacing): when enabled, the plan runs at
/// the rate beta gamma of the tank (low-passed), so that a plan the tank cannot pay waits for it
/// instead of running away from the robot (components/control/README.md). Off by default: the
/// paper's plan runs in the controller's time.
struct PlanPacing {
  bool enabled = false;
  double time_constant = 0.05;  ///< [s] of the rate's first-order filter
};

/// Processing of the wrist F/T reading before the force task and the detector see it.
struct ForceSensorSettings {
  /// [s] first-order low-pass of the contact wrench (0 = raw). The PI+ law of eq. 6 with
  /// Table II's P_F = 10 on a rigid contact whose force follows the command within one step
  /// is a loop of gain -10 (a period-2 limit cycle); the filter makes it stable (README).
  double filter_time_constant = 0.02;
};

/// The names a scripted scenario's planner section gives (planner.*): the supervisor keys on
/// them, the planner plans with them. A walk has only posture_task.
struct ScriptNames {
  std::string tool_frame, hand_task, contact, force_task, target_body, posture_task;
};

struct Scenario {
  std::string file;  ///< absolute path of the scenario file
  std::string dir;   ///< its folder: relative paths inside start here
  std::string name;
  double duration = 0.0;
  std::string robot_yaml;  ///< absolute
  // sim
  std::string sim_config;   ///< absolute plant configuration
  config::Node sim_bodies;  ///< sim.bodies (a list), for the plant's world (sim_bridge reads it)
  /// Overrides of keys of the plant file (`sim.<key>...` that the scenario's sim section does not
  /// have), relative to that file's root; sim_bridge applies them when it loads it.
  std::vector<std::string> sim_overrides;
  std::vector<ScenarioBody> bodies;
  // controller
  std::string controller_source;  ///< absolute path of controller.config
  config::Node controller;        ///< the controller config merged with the scenario's section
  std::string mode;               ///< controller mode after the merge (passive | classic)
  wbc::ContactLossParameters contact_loss;
  LossResponse response;
  ForceSensorSettings force_sensor;
  PlanPacing pacing;
  // planner
  config::Node planner;              ///< the planner section (its timeline, terrain: planning)
  ScriptNames script;                ///< its names
  std::optional<WalkSettings> walk;  ///< planner.walk, read (nullopt: not a walk)
  // monitor
  config::MonitorSection monitor;
  config::Node root;  ///< the whole scenario after the overrides

  /// The body named `name`; throws ScenarioError listing the known ones.
  const ScenarioBody& body(const std::string& name) const;
};

/// Reads the scenario, applies every override `a.b.0.c=value` (config::applySets: value parsed
/// as YAML; list indices as numbers; the path must exist up to its last key) and interprets
/// it. The controller section's keys, except `config`, `contact_loss`, `response` and
/// `force_sensor`, are merged into the controller configuration file (config::Node::merged).
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace passid::scenario
