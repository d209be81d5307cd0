// JSON conversions for the CLI: Eigen vectors/matrices and placements in, out and checked.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "passid/dynamics/spatial.hpp"

namespace passid::cli {

/// A user-facing input error: the message names the field and the value at fault.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

nlohmann::json vectorToJson(const Eigen::Ref<const Eigen::VectorXd>& v);
nlohmann::json matrixToJson(const Eigen::Ref<const Eigen::MatrixXd>& m);  ///< rows of numbers
nlohmann::json placementToJson(const dynamics::SE3& M);  ///< translation + rotation

/// A vector of exactly `size` finite numbers from json[field]; `where` names the document.
Eigen::VectorXd vectorField(const nlohmann::json& json, const std::string& field, int size,
                            const std::string& where);

/// Parses a JSON document given inline ("{...}") or as the path of a file.
nlohmann::json readJsonArgument(const std::string& text_or_path);

}  // namespace passid::cli
