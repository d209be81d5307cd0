// Loads a scenario file (config/scenarios/*.yaml) with `key.path=value` overrides applied first.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "passid/wbc/contact_loss_detector.hpp"

namespace passid::planner_bridge {

/// A bad scenario: the message names the file, the field and the value.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The finite number at `n` into *x; "" or why not ("'abc' is not a number", "value .nan is not
/// finite"), for the caller to prefix with its file and field. Every scenario section reads its
/// numbers with it.
inline std::string readFiniteNumber(const YAML::Node& n, double* x) {
  try {
    *x = n.as<double>();
  } catch (const YAML::Exception&) {
    return "'" + YAML::Dump(n) + "' is not a number";
  }
  if (!std::isfinite(*x)) return "value " + YAML::Dump(n) + " is not finite";
  return "";
}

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

/// Processing of the wrist F/T reading before the force task and the detector see it.
struct ForceSensorSettings {
  /// [s] first-order low-pass of the contact wrench (0 = raw). The PI+ law of eq. 6 with
  /// Table II's P_F = 10 on a rigid contact whose force follows the command within one step
  /// is a loop of gain -10 (a period-2 limit cycle); the filter makes it stable (README).
  double filter_time_constant = 0.02;
};

/// Post-run analysis settings (monitor section).
struct MonitorSettings {
  double tolerance = 1e-6;    ///< [W] slack of the consistency check Hdot <= -v^T N^T tau
  /// [J] slack of the independent check W(t) <= H(0) - E_min (optional key)
  double independent_tolerance = 1e-3;
  double fall_height = 0.8;   ///< [m] the base below this counts as a fall
  double force_settle = 2.0;  ///< [s] skipped at the start of a force plateau in the RMS
};

struct Scenario {
  std::string file;  ///< absolute path of the scenario file
  std::string dir;   ///< its folder: relative paths inside start here
  std::string name;
  double duration = 0.0;
  std::string robot_yaml;  ///< absolute
  std::string sim_config;  ///< absolute plant configuration
  YAML::Node sim_bodies;   ///< sim.bodies (a sequence), to add to the plant's world
  std::vector<ScenarioBody> bodies;
  std::string controller_source;  ///< absolute path of controller.config
  YAML::Node controller;          ///< the controller config merged with the scenario's section
  std::string mode;               ///< controller mode after the merge (passive | classic)
  wbc::ContactLossParameters contact_loss;
  LossResponse response;
  ForceSensorSettings force_sensor;
  YAML::Node planner;  ///< the planner section
  MonitorSettings monitor;
  YAML::Node root;  ///< the whole scenario after the overrides

  /// The body named `name`; throws ScenarioError listing the known ones.
  const ScenarioBody& body(const std::string& name) const;
};

/// Reads the scenario, applies every override `a.b.0.c=value` (value parsed as YAML; list
/// indices as numbers; the path must exist up to its last key) and interprets it. The
/// controller section's keys, except `config`, `contact_loss`, `response` and `force_sensor`, are
/// merged into the controller configuration file: maps key by key, lists of named entries
/// (contacts, tasks) entry by entry by `name`, anything else replaced.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Applies one override to a YAML tree; `source` names the tree in errors.
void applyOverride(YAML::Node root, const std::string& assignment, const std::string& source);
/// Deep merge of `over` into a copy of `base` (rules of loadScenario).
YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& over);

}  // namespace passid::planner_bridge
