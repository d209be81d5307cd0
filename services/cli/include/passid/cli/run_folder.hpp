// The run folder of `passid run`: its default name, its sub-folders and its JSON files.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace passid::cli {

/// runs/<scenario name>-<UTC time, 20261214T232500Z> (relative to the working directory).
std::string defaultRunDirectory(const std::string& scenario_name);
/// Creates DIR, DIR/topics, DIR/logs and DIR/plots; throws naming the folder on failure.
void makeRunFolder(const std::string& dir);
/// Writes pretty JSON to path, whole or not at all (throws naming it and the reason).
void writeJsonFile(const std::string& path, const nlohmann::json& j);

}  // namespace passid::cli
