// `passid model inspect|eval`: look at a robot model and evaluate its dynamics at a state.
#pragma once

#include <CLI/CLI.hpp>

namespace passid::cli {

/// Adds the `model` subcommand (with `inspect` and `eval`) to the app.
void addModelCommand(CLI::App& app);

}  // namespace passid::cli
