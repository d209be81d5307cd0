// `passid param list|get|set`: a component's runtime parameters over DDS.
#pragma once

#include <CLI/CLI.hpp>

namespace passid::cli {

/// Exit status: 0 done/accepted, 3 rejected, 4 no answer (or no such parameter for get).
void addParamCommand(CLI::App& app);

}  // namespace passid::cli
