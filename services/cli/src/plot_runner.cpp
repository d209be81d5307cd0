// makePlots: one child process running the matplotlib script.
#include "passid/cli/plot_runner.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "passid/cli/child_process.hpp"
#include "passid/config/paths.hpp"

namespace passid::cli {
namespace fs = std::filesystem;

std::string plotScript() {
  return config::dataFile("plot/plot_run.py", "services/plot/plot_run.py");
}

std::string makePlots(const std::string& dir) {
  const std::string python = "/usr/bin/python3", script = plotScript();
  if (::access(python.c_str(), X_OK) != 0)
    return "no plots: " + python + " is missing (bash services/setup.sh installs it)";
  if (!fs::exists(script)) return "no plots: the script " + script + " is missing";
  const std::string log = (fs::path(dir) / "logs" / "plot.log").string();
  ChildProcess plot("plot", {python, script, dir}, log);
  if (!plot.waitFor(std::chrono::minutes(2))) {
    plot.stop(std::chrono::seconds(2));
    return "no plots: " + script + " took longer than 2 min (see " + log + ")";
  }
  if (plot.exitCode() == 3)
    return "no plots: python3-matplotlib is missing (bash services/setup.sh installs it)";
  if (plot.exitCode() != 0)
    return "plots incomplete: " + script + " " + plot.describeExit() + ":\n" + fileTail(log, 8);
  return "";
}

}  // namespace passid::cli
