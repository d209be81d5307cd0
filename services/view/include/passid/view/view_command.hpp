// `passid view`: the web page of a live system or of a run folder.
#pragma once

#include <CLI/CLI.hpp>

namespace passid::view {

void addViewCommand(CLI::App& app);

/// The built page: --web-dir, else the installed <prefix>/share/passid/view, else the build
/// tree's (the bundle services/view/CMakeLists.txt makes).
std::string defaultWebDir();

}  // namespace passid::view
