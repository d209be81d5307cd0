// A run folder's copy of the robot_description: topics/robot_description.json (+ .urdf), which
// the recorder writes and `passid view` reads back to draw a replay.
#pragma once

#include <string>

#include "passid_msgs/Robot.h"

namespace passid::cli {

/// Writes <topics_dir>/robot_description.urdf and robot_description.json (the other fields).
/// Returns "" or why a file could not be written.
std::string writeRobotDescription(const std::string& topics_dir, const msg::RobotDescription& d);
/// Reads them back; raises std::runtime_error naming the file and the field at fault.
msg::RobotDescription readRobotDescription(const std::string& topics_dir);

}  // namespace passid::cli
