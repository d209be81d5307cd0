// addComponentOptions: one spelling of the common options for every component.
#include "passid/dds/command_line.hpp"

#include <iostream>

#include "passid/dds/security.hpp"

namespace passid::dds {

void addComponentOptions(CLI::App& app, ComponentOptions& options) {
  app.add_option("--config", options.config, "YAML configuration (a scenario file)")->required();
  app.add_option("--domain", options.dds.domain, "DDS domain id (0..232)")->capture_default_str();
  app.add_option("--namespace", options.dds.ns, "topic namespace")->capture_default_str();
  app.add_option("--dds-profiles", options.dds.profiles_file,
                 "Fast DDS XML profiles file (default: $PASSID_DDS_PROFILES or config/dds)");
  app.add_option("--discovery-server", options.dds.discovery_server,
                 "ip:port of a Fast DDS discovery server (multi-host); default: localhost only");
  app.add_option("--security", options.dds.security_dir,
                 "DDS-Security on, with the files of `passid security init DIR` (default: off)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--rt-priority", options.scheduling.rt_priority,
                 "SCHED_FIFO priority 1..99 of the process (0: the default scheduler)")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
  app.add_option("--cpus", options.scheduling.cpus, "CPUs the process may run on (e.g. 0,1)")
      ->delimiter(',');
}

void addToolSecurityOptions(CLI::App& app, ParticipantOptions& options,
                            const std::string& identity) {
  options.identity = identity;
  std::vector<std::string> names;
  for (const auto& g : securityGrants()) names.push_back(g.identity);
  app.add_option("--security", options.security_dir,
                 "DDS-Security on, with the files of `passid security init DIR` (default: off)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--identity", options.identity, "the identity of DIR to use (with --security)")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
}

bool applyComponentScheduling(const ComponentOptions& options, const std::string& program) {
  const SchedulingResult r = applyScheduling(options.scheduling);
  std::cerr << program << (r.ok ? ": scheduling: " : ": error: ") << r.what << "\n";
  return r.ok;
}

}  // namespace passid::dds
