// `passid param list|get|set`: a component's runtime parameters over DDS.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "passid/dds/participant.hpp"

namespace passid::cli {

/// Exit status: 0 done/accepted, 3 rejected, 4 no answer (or no such parameter for get).
void addParamCommand(CLI::App& app);

/// `passid arm [--ramp S]` and `passid disarm [--ramp S]`: the sim's parameters arm_ramp_s then
/// armed (1 or 0), with the exit status of `param set`.
void addArmCommands(CLI::App& app);

/// A random request id for a ParameterRequest (1 .. 2^32-1).
unsigned freshRequestId();
/// The requester a tool's ParameterRequest carries: "passid <identity|unsecured> <user> pid N".
std::string requesterName(const dds::ParticipantOptions& security);

}  // namespace passid::cli
