// The command-line options every component executable takes (--config, --domain, --namespace ...).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "passid/dds/participant.hpp"
#include "passid/dds/scheduling.hpp"

namespace passid::dds {

struct ComponentOptions {
  std::string config;  ///< the component's YAML (a scenario file or its own config)
  ParticipantOptions dds;
  SchedulingOptions scheduling;  ///< --rt-priority, --cpus
};

/// Adds --config, --domain, --namespace, --dds-profiles, --discovery-server, --security,
/// --rt-priority and --cpus to app.
void addComponentOptions(CLI::App& app, ComponentOptions& options);

/// A tool's --security DIR and --identity NAME (default `identity`, one of
/// dds::securityGrants()), into options.security_dir and options.identity.
void addToolSecurityOptions(CLI::App& app, ParticipantOptions& options,
                            const std::string& identity);

/// Applies options.scheduling (applyScheduling) and logs what it did on stderr as
/// "<program>: scheduling: ..."; false (after the message) when the options are wrong.
bool applyComponentScheduling(const ComponentOptions& options, const std::string& program);

}  // namespace passid::dds
