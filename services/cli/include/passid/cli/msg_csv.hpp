// CSV columns of the recorded topics: a header named from the first sample, one row per sample.
#pragma once

#include <string>

#include "passid_msgs/Events.h"
#include "passid_msgs/Robot.h"
#include "passid_msgs/Telemetry.h"

namespace passid::cli {

/// Appends x in its shortest round-trip form ("nan", "inf" for non-finite).
void appendNumber(std::string& out, double x);

// The header (no newline) takes the array sizes (joints, wrenches) of `first`; every row uses
// them too, so all rows have the header's column count.
std::string csvHeader(const msg::RobotState& first);
void appendCsvRow(std::string& out, const msg::RobotState& s, const msg::RobotState& first);
std::string csvHeader(const msg::JointCommand& first);
void appendCsvRow(std::string& out, const msg::JointCommand& c, const msg::JointCommand& first);
std::string csvHeader(const msg::TankState& first);
void appendCsvRow(std::string& out, const msg::TankState& s, const msg::TankState& first);
std::string csvHeader(const msg::ControllerStatus& first);
void appendCsvRow(std::string& out, const msg::ControllerStatus& s,
                  const msg::ControllerStatus& first);
std::string csvHeader(const msg::PassivityReport& first);
void appendCsvRow(std::string& out, const msg::PassivityReport& r,
                  const msg::PassivityReport& first);
std::string csvHeader(const msg::Event& first);
void appendCsvRow(std::string& out, const msg::Event& e, const msg::Event& first);

}  // namespace passid::cli
