// Builds a Controller from its configuration file (config/controller/talos.yaml), validating every
// field.
#pragma once

#include <memory>
#include <string>

#include "passid/config/error.hpp"
#include "passid/config/node.hpp"
#include "passid/wbc/controller.hpp"

namespace passid::wbc {

/// A bad controller configuration (config::ConfigError): the message names the file, the field
/// and the value.
using config::ConfigError;

/// Reads the settings, contacts, tasks and force tasks; contacts marked active are activated
/// at configuration q0, task references start at q0 (posture, CoM, frames).
std::unique_ptr<Controller> buildControllerFromYaml(const dynamics::Model& model,
                                                    const std::string& path,
                                                    const Eigen::VectorXd& q0);
/// The same from an already read (e.g. a scenario's merged) configuration; its file names it
/// in errors.
std::unique_ptr<Controller> buildControllerFromConfig(const dynamics::Model& model,
                                                      const config::Node& root,
                                                      const Eigen::VectorXd& q0);

}  // namespace passid::wbc
