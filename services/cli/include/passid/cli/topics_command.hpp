// `passid topics`: the topic table (name, type, writer, QoS profiles).
#pragma once

#include <CLI/CLI.hpp>

namespace passid::cli {

void addTopicsCommand(CLI::App& app);

}  // namespace passid::cli
