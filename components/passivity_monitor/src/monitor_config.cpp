// loadMonitorConfig: yaml-cpp, --set overrides, range checks with the culprit named.
#include "passid/passivity_monitor/monitor_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

namespace passid::passivity_monitor {

namespace {

// Sets node[a][b]... = value for the dotted path (creating maps on the way).
void setPath(YAML::Node root, const std::string& path, const YAML::Node& value,
             const std::string& where) {
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) keys.push_back(k);
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    if (keys[i].empty()) throw ConfigError(where + ": empty key in '" + path + "'");
    if (node[keys[i]] && !node[keys[i]].IsMap())
      throw ConfigError(where + ": '" + keys[i] + "' of '" + path + "' is not a map");
    node.reset(node[keys[i]]);
  }
  node[keys.back()] = value;
}

double readNumber(const YAML::Node& section, const char* key, double fallback, double lo, double hi,
                  const std::string& file) {
  const YAML::Node n = section[key];
  if (!n) return fallback;
  const std::string field = std::string("monitor.") + key;
  if (!n.IsScalar()) throw ConfigError(file + ": " + field + ": is not a number (not a scalar)");
  const std::string text = n.Scalar();
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(file + ": " + field + ": '" + text + "' is not a number");
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream m;
    m << file << ": " << field << ": " << text << " is outside [" << lo << ", " << hi << "]";
    throw ConfigError(m.str());
  }
  return v;
}

}  // namespace

MonitorConfig loadMonitorConfig(const std::string& file, const std::vector<std::string>& sets) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ConfigError(file + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": not valid YAML: " + e.what());
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(file + ": the top level is not a map");
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (s.rfind("monitor.", 0) != 0) continue;  // another component's key
    const std::string where = "--set " + s;
    if (eq == std::string::npos) throw ConfigError(where + ": expected key=value");
    YAML::Node value;
    try {
      value = YAML::Load(s.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError(where + ": the value is not valid YAML: " + e.what());
    }
    setPath(root, s.substr(0, eq), value, where);
  }
  MonitorConfig c;
  const YAML::Node m = root["monitor"];
  if (!m || m.IsNull()) return c;
  if (!m.IsMap()) throw ConfigError(file + ": monitor: is not a map");
  Tolerances& t = c.tolerances;
  t.rate = readNumber(m, "tolerance", t.rate, 0.0, kMaxRateTolerance, file);
  t.independent =
      readNumber(m, "independent_tolerance", t.independent, 0.0, kMaxIndependentTolerance, file);
  t.tank = readNumber(m, "tank_tolerance", t.tank, 0.0, kMaxTankTolerance, file);
  const double w = readNumber(m, "match_window", c.match_window, 2, 65536, file);
  if (w != std::floor(w))
    throw ConfigError(file + ": monitor.match_window: " + m["match_window"].Scalar() +
                      " is not an integer");
  c.match_window = static_cast<int>(w);
  return c;
}

}  // namespace passid::passivity_monitor
