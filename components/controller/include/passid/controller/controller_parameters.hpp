// The controller's runtime parameters (task gains and weights, tank bounds, mode) and the rules
// that keep a passive controller passive across a change (README.md, "Runtime gain changes").
#pragma once

#include "passid/dds/parameter_server.hpp"

namespace passid::controller {

class ControllerComponent;

/// Declares tasks.<name>.kp|kd|weight, tank.e_max|e_min|p_low and mode on `server`.
void declareControllerParameters(ControllerComponent& component, dds::ParameterServer& server);

}  // namespace passid::controller
