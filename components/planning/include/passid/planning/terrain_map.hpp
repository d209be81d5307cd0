// Terrain map for the planner bridge: OctoMap octree of ground and boxes, height/support queries.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "passid/config/node.hpp"
#include "passid/scenario/scenario.hpp"

namespace octomap {
class OcTree;
}

namespace passid::planning {

/// How the terrain map is made (scenario key planner.terrain).
struct TerrainSettings {
  Eigen::Vector3d min{-1.0, -1.0, -0.05}, max{2.5, 1.0, 0.5};  ///< map extent [m]
  double resolution = 0.01;                                    ///< voxel edge [m]
  std::string bt_file;  ///< absolute; when set, build() loads the octree from this .bt instead
  std::string save_bt;  ///< absolute; when set, build() also writes the octree there
};

/// Reads a map {min: [x,y,z], max: [x,y,z], resolution: r, bt_file: path, save_bt: path}.
/// Every key is optional (an absent, null or empty node gives the defaults); relative paths
/// start at `dir`; an empty path means "not set"; bt_file must exist. Errors (ConfigError)
/// name the node's file, the field (planner.terrain.<key>) and the value: unknown key, not a
/// number, non-finite, resolution <= 0, a list that is not 3 numbers, min >= max on an axis, an
/// extent beyond the octree's key range (+-32767 voxels around 0) or of more than 1e8 voxel
/// columns. The same numbers are checked again by build() (for settings made in code).
TerrainSettings parseTerrainSettings(const config::Node& node, const std::string& dir);

/// An occupancy octree of the world the feet walk on, with its top-surface height field.
///
/// Voxel i of an axis spans [i r, (i+1) r) (r = resolution; OctoMap's key grid), so every
/// height is quantised to the resolution: a height is (index of the top face) * r, exact at
/// voxel boundaries (the ground comes out as 0, a box spanning z in [0, 0.05] at r = 0.01 as
/// 0.05). The map is immutable once made; copies share it; const queries are thread-safe.
class TerrainMap {
 public:
  /// An empty map: resolution() 0, every query false, save() throws.
  TerrainMap() = default;

  /// Occupied voxels: the ground, the two voxel layers under z = 0 (z in [-2r, 0]) over every
  /// column of the x-y extent, and every box of `bodies` (centre `position`, full sizes `size`,
  /// `orientation`; all bodies are used, static or not, removed later or not): each voxel
  /// whose centre lies in the box (1e-9 m slack) and in the extent. The extent's columns and
  /// layers are the voxels whose centres lie in [min, max]. With `bt_file` set the octree is
  /// read from it instead (load(); its resolution and extent win over the settings'); with
  /// `save_bt` set it is also written there. Bad settings or bodies throw ScenarioError.
  static TerrainMap build(const TerrainSettings& settings,
                          const std::vector<scenario::ScenarioBody>& bodies);

  /// Reads an OctoMap binary tree (.bt). The extent is that of its occupied voxels. Throws
  /// ScenarioError naming the file when it is missing, unreadable, not an octree or has no
  /// occupied voxel.
  static TerrainMap load(const std::string& bt_path);

  /// Writes the octree as an OctoMap binary tree (.bt, occupancy bits only); ScenarioError
  /// naming the file on failure.
  void save(const std::string& bt_path) const;

  /// Voxel edge [m] (0 for an empty map).
  double resolution() const;
  /// Box of the occupied voxels [m]: x-y the columns, z the lowest bottom and highest top face.
  Eigen::Vector3d extentMin() const;
  Eigen::Vector3d extentMax() const;
  /// The octree itself (e.g. to publish or draw it); an empty map has none (nullptr).
  const octomap::OcTree* octree() const;

  struct Surface {
    double height = 0.0;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  };
  /// Top surface under (x, y): `height` is the top face of the highest occupied voxel of that
  /// column; `normal` the least-squares plane through the tops of the columns within +-5 cm
  /// (at least +-2 voxels; those inside the map and not empty) around it: a step within 5 cm
  /// tilts it; supportAt() is the query for a foot. False outside the x-y extent or when the
  /// column is empty.
  bool surfaceAt(double x, double y, Surface& out) const;

  struct Support {
    double height = 0.0;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    bool flat = true;
    double height_spread = 0.0;
  };
  /// Support of a rectangular sole centred at (x, y), heading `yaw`, half sizes (hx, hy) >= 0:
  /// samples the sole on a grid no coarser than the resolution, corners included. `height`: the
  /// highest sample's surface (the sole rests on the highest point); `normal`: the
  /// least-squares plane through the samples' surface points (unit, z > 0; +z when the samples
  /// are all one point); `height_spread`: highest - lowest sample; `flat`: spread <= tolerance
  /// (false on a step edge, and also on a slope steeper than tolerance across the sole).
  /// False when a sample is outside the x-y extent or over an empty column. Negative or
  /// non-finite sizes or tolerance throw std::invalid_argument.
  bool supportAt(double x, double y, double yaw, double hx, double hy, Support& out,
                 double tolerance = 0.005) const;

 private:
  struct Data;
  explicit TerrainMap(std::shared_ptr<const Data> data);
  std::shared_ptr<const Data> d_;
};

}  // namespace passid::planning
