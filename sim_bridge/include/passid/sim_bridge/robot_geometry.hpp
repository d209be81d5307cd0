// The URDF's primitive collision shapes and link tree, read with urdfdom for the plant's colliders.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "passid/dynamics/spatial.hpp"

namespace passid::sim_bridge {

/// One primitive collision shape of a URDF link, placed in that link's frame.
struct CollisionShape {
  enum class Type { Box, Cylinder, Sphere };
  Type type = Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: full sizes; cylinder: (r, r, length)
                                                   ///< along z; sphere: (r, r, r)
  dynamics::SE3 link_M_shape;                      ///< shape centre and axes in the link frame
};

/// Per URDF link: its parent link (empty for the root) and its collision shapes.
struct LinkGeometry {
  std::string name;
  std::string parent;
  std::vector<CollisionShape> shapes;
};

/// All links of a URDF (any order). Raises std::runtime_error naming the file when it cannot be
/// read, and naming the link when a collision is a mesh (the plant takes primitives only).
std::vector<LinkGeometry> readRobotGeometry(const std::string& urdf_path);
/// The same from URDF text (a robot_description's); `source` names it in the errors.
std::vector<LinkGeometry> readRobotGeometryFromString(const std::string& urdf_xml,
                                                      const std::string& source);

/// True when `link` is `root` or lies below it in the tree.
bool isInSubtree(const std::vector<LinkGeometry>& links, const std::string& link,
                 const std::string& root);

}  // namespace passid::sim_bridge
