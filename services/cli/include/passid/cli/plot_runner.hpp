// Runs services/plot/plot_run.py on a run folder (a missing python or matplotlib is a warning).
#pragma once

#include <string>

namespace passid::cli {

/// The plotting script: installed (share/passid/plot/plot_run.py) or the source tree's.
std::string plotScript();

/// Runs /usr/bin/python3 plot_run.py DIR (log in DIR/logs/plot.log, at most two minutes).
/// Returns "" when DIR/plots/*.png were written, else a warning saying why not.
std::string makePlots(const std::string& dir);

}  // namespace passid::cli
