// Builds a free-floating Model from URDF text or a URDF file (urdfdom).
#pragma once

#include <string>

#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

/// Parses the URDF at `path`; raises ModelError naming the file and the fault.
Model buildModelFromUrdfFile(const std::string& path);
/// Parses URDF text; `source` names it in error messages.
Model buildModelFromUrdfString(const std::string& urdf_xml, const std::string& source = "<string>");

}  // namespace passid::dynamics
