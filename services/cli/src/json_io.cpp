// JSON conversions for the CLI.
#include "passid/cli/json_io.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace passid::cli {

nlohmann::json vectorToJson(const Eigen::Ref<const Eigen::VectorXd>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

nlohmann::json matrixToJson(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) out.push_back(vectorToJson(m.row(r).transpose()));
  return out;
}

nlohmann::json placementToJson(const dynamics::SE3& M) {
  return {{"translation", vectorToJson(M.p)}, {"rotation", matrixToJson(M.R)}};
}

Eigen::VectorXd vectorField(const nlohmann::json& json, const std::string& field, int size,
                            const std::string& where) {
  if (!json.contains(field)) throw InputError(where + ": missing field '" + field + "'");
  const nlohmann::json& arr = json.at(field);
  if (!arr.is_array())
    throw InputError(where + ": field '" + field + "' must be an array of numbers");
  if (static_cast<int>(arr.size()) != size)
    throw InputError(where + ": field '" + field + "' has " + std::to_string(arr.size()) +
                     " entries, expected " + std::to_string(size));
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) {
    const nlohmann::json& x = arr[i];
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      throw InputError(where + ": " + field + "[" + std::to_string(i) + "] = " + x.dump() +
                       " is not a finite number");
    v[i] = x.get<double>();
  }
  return v;
}

nlohmann::json readJsonArgument(const std::string& text_or_path) {
  std::string text = text_or_path, where = "--state";
  const auto first = text.find_first_not_of(" \t\n");
  if (first == std::string::npos || (text[first] != '{' && text[first] != '[')) {
    std::ifstream in(text_or_path);
    if (!in) throw InputError(text_or_path + ": cannot open the state file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
    where = text_or_path;
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(where + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace passid::cli
