// `passid run <scenario.yaml>`: the services as child processes, a recorder, a run folder.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace passid::cli {

struct RunOptions {
  std::string scenario;
  std::vector<std::string> sets;  ///< key.path=value overrides, passed to every service
  std::string out;                ///< run folder ("" : runs/<name>-<UTC time>)
  bool compare = false;           ///< passive then classic, in out/passive and out/classic
  std::string mode = "lockstep";  ///< lockstep | realtime (the sim's)
  int domain = 0;
  std::string ns = "/talos";
  bool quiet = false;
  bool check = false;           ///< validate everything the services would read, start nothing
  double stall_timeout = 60.0;  ///< [s] wall time without progress in sim time before giving up
  int rt_priority = 0;          ///< SCHED_FIFO priority of the sim and the controller (0: default)
  bool pin = false;             ///< the sim on the first CPU, the controller on the last
  bool composed = false;        ///< the four components in one passid-container process
  std::string security_dir;     ///< DDS-Security (passid security init): "" is off
  bool disarmed = false;        ///< real time: the plant holds damping until `passid arm`
};

/// Adds the `run` subcommand; its callback throws ExitStatus on a non-zero status (2: a bad
/// scenario or override, 1: a service failed or is missing, 130: interrupted).
void addRunCommand(CLI::App& app);

/// The whole command; returns the exit status.
int runCommand(const RunOptions& options);

}  // namespace passid::cli
