// Where passid's data (config/, the plot script) is: installed beside the executable, or the source
// tree.
#pragma once

#include <string>

namespace passid::config {

/// <prefix>/share/passid when the running executable is an installed one (<prefix>/bin/...,
/// found from /proc/self/exe, the data folder holding config/); "" when it runs from a build tree.
std::string installedDataDir();

/// The config/ folder: the installed one (installedDataDir()/config) or the source tree's.
std::string configDir();

/// A file of the data: installedDataDir()/installed_path when installed, else
/// <source tree>/source_path (e.g. "plot/plot_run.py" and "services/plot/plot_run.py").
std::string dataFile(const std::string& installed_path, const std::string& source_path);

}  // namespace passid::config
