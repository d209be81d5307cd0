// The command-line options every component executable takes (--config, --domain, --namespace ...).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "passid/dds/participant.hpp"

namespace passid::dds {

struct ComponentOptions {
  std::string config;  ///< the component's YAML (a scenario file or its own config)
  ParticipantOptions dds;
};

/// Adds --config, --domain, --namespace, --dds-profiles, --discovery-server to app.
void addComponentOptions(CLI::App& app, ComponentOptions& options);

}  // namespace passid::dds
