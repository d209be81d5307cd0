// Reads the URDF's primitive collision shapes and parent links with urdfdom.
#include "passid/sim_bridge/robot_geometry.hpp"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace passid::sim_bridge {

namespace {

dynamics::SE3 toSE3(const urdf::Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return {q.normalized().toRotationMatrix(),
          Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z)};
}

}  // namespace

std::vector<LinkGeometry> readRobotGeometry(const std::string& urdf_path) {
  if (!std::filesystem::is_regular_file(urdf_path))
    throw std::runtime_error("sim_bridge: URDF file '" + urdf_path + "' does not exist");
  std::ifstream in(urdf_path);
  std::ostringstream text;
  text << in.rdbuf();
  return readRobotGeometryFromString(text.str(), urdf_path);
}

std::vector<LinkGeometry> readRobotGeometryFromString(const std::string& urdf_xml,
                                                      const std::string& source) {
  const std::string& urdf_path = source;
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw std::runtime_error("sim_bridge: cannot parse URDF '" + urdf_path + "'");
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  std::vector<LinkGeometry> out;
  out.reserve(links.size());
  for (const auto& link : links) {
    LinkGeometry g;
    g.name = link->name;
    if (const auto parent = link->getParent()) g.parent = parent->name;
    for (const auto& col : link->collision_array) {
      if (!col || !col->geometry) continue;
      CollisionShape s;
      s.link_M_shape = toSE3(col->origin);
      switch (col->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*col->geometry);
          s.type = CollisionShape::Type::Box;
          s.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cyl = static_cast<const urdf::Cylinder&>(*col->geometry);
          s.type = CollisionShape::Type::Cylinder;
          s.size = Eigen::Vector3d(cyl.radius, cyl.radius, cyl.length);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sph = static_cast<const urdf::Sphere&>(*col->geometry);
          s.type = CollisionShape::Type::Sphere;
          s.size = Eigen::Vector3d::Constant(sph.radius);
          break;
        }
        default:
          throw std::runtime_error("sim_bridge: " + urdf_path + ": link '" + link->name +
                                   "' has a mesh collision; the plant takes boxes, cylinders "
                                   "and spheres only");
      }
      // the model loader checked every number of this file; this guards the plant's own read
      if (!s.size.allFinite() || !(s.size.minCoeff() > 0.0))
        throw std::runtime_error("sim_bridge: " + urdf_path + ": link '" + link->name +
                                 "' has a collision shape with a non-positive or non-finite size");
      if (!s.link_M_shape.R.allFinite() || !s.link_M_shape.p.allFinite())
        throw std::runtime_error("sim_bridge: " + urdf_path + ": link '" + link->name +
                                 "' has a collision origin that is not finite");
      g.shapes.push_back(s);
    }
    out.push_back(std::move(g));
  }
  return out;
}

bool isInSubtree(const std::vector<LinkGeometry>& links, const std::string& link,
                 const std::string& root) {
  std::string current = link;
  for (std::size_t guard = 0; guard <= links.size() && !current.empty(); ++guard) {
    if (current == root) return true;
    std::string parent;
    for (const auto& l : links)
      if (l.name == current) parent = l.parent;
    current = parent;
  }
  return false;
}

}  // namespace passid::sim_bridge
