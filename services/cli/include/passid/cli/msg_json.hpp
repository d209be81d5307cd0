// JSON views of the DDS samples `passid echo` prints (one line per sample).
#pragma once

#include <nlohmann/json.hpp>

#include "passid_msgs/Events.h"
#include "passid_msgs/Parameters.h"
#include "passid_msgs/Robot.h"
#include "passid_msgs/Telemetry.h"

namespace passid::cli {

nlohmann::json toJson(const msg::RobotState& s);
nlohmann::json toJson(const msg::TankState& s);
nlohmann::json toJson(const msg::ControllerStatus& s);
nlohmann::json toJson(const msg::PassivityReport& r);
nlohmann::json toJson(const msg::Event& e);
nlohmann::json toJson(const msg::ParameterEvent& e);

/// "declared", "accepted" or "rejected".
const char* parameterKindName(int kind);

}  // namespace passid::cli
