// The JSON messages of the viewer's stream (web/PROTOCOL.md) that live and replay views share.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "passid_msgs/Events.h"
#include "passid_msgs/Parameters.h"

namespace passid::view {

/// One row of the strip charts: the fields of one TankState (its t and seq) and the newest
/// ControllerStatus, PassivityReport and RobotState values at that time (nullopt: none yet).
struct SeriesRow {
  double t = 0.0;
  std::uint64_t seq = 0;
  double energy = 0.0, e_min = 0.0, e_max = 0.0, alpha = 0.0, beta = 0.0, gamma = 0.0;
  std::optional<double> force_desired, force_measured, margin, com_z, base_z;
};

nlohmann::json rowJson(const SeriesRow& row);
/// {"type":"series","rows":[...]} of rows[from, end).
nlohmann::json seriesMessage(const std::vector<SeriesRow>& rows, std::size_t from = 0);
/// An event / a parameter event as `passid echo` prints it (cli::toJson), with its "type".
nlohmann::json eventMessage(const msg::Event& e);
nlohmann::json paramMessage(const msg::ParameterEvent& e);
nlohmann::json verdictMessage(const msg::ParameterVerdict& v);
/// A verdict the server gives itself: "no_answer" or "invalid", with why.
nlohmann::json verdictMessage(unsigned request_id, const std::string& component,
                              const std::string& name, const std::string& kind,
                              const std::string& reason);
nlohmann::json helloMessage(const std::string& mode, const std::string& source, double plot_hz,
                            double pose_hz, std::optional<double> duration);
nlohmann::json statusMessage(const std::string& text);

}  // namespace passid::view
