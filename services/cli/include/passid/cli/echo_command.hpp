// `passid echo <topic>`: prints a topic's samples as one JSON line each.
#pragma once

#include <CLI/CLI.hpp>

namespace passid::cli {

void addEchoCommand(CLI::App& app);

}  // namespace passid::cli
