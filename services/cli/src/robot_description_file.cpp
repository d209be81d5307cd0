// The URDF as its own file (readable, diffable), the rest as JSON.
#include "passid/cli/robot_description_file.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace passid::cli {
namespace {

std::string path(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

template <class Seq>
nlohmann::json strings(const Seq& s) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& x : s) out.push_back(x.to_string());
  return out;
}

}  // namespace

std::string writeRobotDescription(const std::string& dir, const msg::RobotDescription& d) {
  const std::string urdf = path(dir, "robot_description.urdf");
  const std::string json = path(dir, "robot_description.json");
  std::ofstream u(urdf);
  u << d.urdf();
  if (!u.good()) return "cannot write " + urdf;
  nlohmann::json j = {{"robot_name", d.robot_name().to_string()},
                      {"urdf_file", "robot_description.urdf"},
                      {"joint_names", strings(d.joint_names())},
                      {"wrench_names", strings(d.wrench_names())},
                      {"wrench_frames", strings(d.wrench_frames())},
                      {"time_step", d.time_step()},
                      {"lockstep", d.lockstep()},
                      {"initial_q", d.initial_q()}};
  std::ofstream o(json);
  o << j.dump(2) << "\n";
  if (!o.good()) return "cannot write " + json;
  return "";
}

msg::RobotDescription readRobotDescription(const std::string& dir) {
  const std::string json = path(dir, "robot_description.json");
  std::ifstream in(json);
  if (!in)
    throw std::runtime_error(json + ": no such file (runs recorded before passid view have none)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(json + ": not JSON: " + e.what());
  }
  msg::RobotDescription d;
  const auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw std::runtime_error(json + ": field '" + key + "' missing");
    return j[key];
  };
  const auto names = [&](const char* key, std::size_t max) {
    std::vector<eprosima::fastrtps::fixed_string<64>> out;
    const auto& a = field(key);
    if (!a.is_array() || a.size() > max)
      throw std::runtime_error(json + ": field '" + key + "' must be a list of at most " +
                               std::to_string(max) + " names");
    for (const auto& x : a) {
      if (!x.is_string() || x.get<std::string>().size() > 63)
        throw std::runtime_error(json + ": field '" + key + "': " + x.dump() +
                                 " is not a name of at most 63 characters");
      out.emplace_back(x.get<std::string>());
    }
    return out;
  };
  try {
    d.robot_name(field("robot_name").get<std::string>());
    d.joint_names(names("joint_names", 64));
    d.wrench_names(names("wrench_names", 8));
    d.wrench_frames(names("wrench_frames", 8));
    d.time_step(field("time_step").get<double>());
    d.lockstep(field("lockstep").get<bool>());
    d.initial_q(field("initial_q").get<std::vector<double>>());
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(json + ": " + e.what());
  }
  const std::string urdf = path(dir, field("urdf_file").get<std::string>().c_str());
  std::ifstream u(urdf);
  if (!u) throw std::runtime_error(json + ": field 'urdf_file': cannot read " + urdf);
  std::ostringstream text;
  text << u.rdbuf();
  d.urdf(text.str());
  return d;
}

}  // namespace passid::cli
