// Builds a Controller from a YAML file (config/controller/talos.yaml), validating every field.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "passid/wbc/controller.hpp"

namespace YAML {
class Node;
}

namespace passid::wbc {

/// A bad controller configuration: the message names the file, the field and the value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the settings, contacts, tasks and force tasks; contacts marked active are activated
/// at configuration q0, task references start at q0 (posture, CoM, frames).
std::unique_ptr<Controller> buildControllerFromYaml(const dynamics::Model& model,
                                                    const std::string& path,
                                                    const Eigen::VectorXd& q0);
/// The same from an already parsed (e.g. merged) YAML node; `source_name` names it in errors.
std::unique_ptr<Controller> buildControllerFromYamlNode(const dynamics::Model& model,
                                                        const YAML::Node& root,
                                                        const Eigen::VectorXd& q0,
                                                        const std::string& source_name);

}  // namespace passid::wbc
