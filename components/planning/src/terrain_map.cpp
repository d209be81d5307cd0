// Terrain map: the octree filled from the ground and the scenario's boxes, its .bt file, and the
// top-surface height field derived from its occupied leaves.
#include "passid/planning/terrain_map.hpp"

#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace passid::planning {
namespace fs = std::filesystem;

namespace {

constexpr double kSlack = 1e-9;           // [m] a voxel centre this close to a box face is inside
constexpr int kEmpty = INT_MIN;           // height field: no occupied voxel in the column
constexpr int kMaxIndex = 32767;          // OctoMap's 16-bit keys: voxel indices -32768..32767
constexpr int kMaxSamplesPerAxis = 1001;  // supportAt: bounds the cost of huge soles
constexpr double kMaxColumns = 1e8;       // height field cap (400 MB), the ground fill's too
constexpr double kNormalWindow = 0.05;    // [m] surfaceAt: half width of the normal's plane fit

std::string num(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;  // (a chain of string + trips GCC 12's -Wrestrict here)
  s.precision(10);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

// Checks the numbers of the settings; `fail(key, what)` throws.
void checkSettings(const TerrainSettings& s,
                   const std::function<void(const std::string&, const std::string&)>& fail) {
  if (!std::isfinite(s.resolution))
    fail("resolution", "value " + num(s.resolution) + " is not finite");
  if (s.resolution <= 0.0) fail("resolution", "value " + num(s.resolution) + " must be > 0");
  if (!s.min.allFinite()) fail("min", "value " + vec(s.min) + " is not finite");
  if (!s.max.allFinite()) fail("max", "value " + vec(s.max) + " is not finite");
  static const char* const axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (!(s.min[k] < s.max[k]))
      fail("min", "value " + vec(s.min) + " is not below max " + vec(s.max) + " on " + axis[k]);
  }
  const double columns =
      (s.max.x() - s.min.x()) * (s.max.y() - s.min.y()) / (s.resolution * s.resolution);
  if (columns > kMaxColumns)
    fail("resolution", "value " + num(s.resolution) + " gives " + num(columns) +
                           " voxel columns over the extent, more than " + num(kMaxColumns));
  const double range = kMaxIndex * s.resolution;
  if (s.min.cwiseAbs().maxCoeff() > range)
    fail("min", "value " + vec(s.min) + " is beyond the octree's range (+-" + num(range) +
                    " m at resolution " + num(s.resolution) + ")");
  if (s.max.cwiseAbs().maxCoeff() > range)
    fail("max", "value " + vec(s.max) + " is beyond the octree's range (+-" + num(range) +
                    " m at resolution " + num(s.resolution) + ")");
}

// Voxel indices i whose centres (i + 0.5) r lie in [a, b] (empty when lo > hi).
int firstCentreAtOrAbove(double a, double r) {
  return static_cast<int>(std::ceil(a / r - 0.5 - kSlack));
}
int lastCentreAtOrBelow(double b, double r) {
  return static_cast<int>(std::floor(b / r - 0.5 + kSlack));
}

// Unit normal (z > 0) of the least-squares plane z = a x + b y + c through `pts`; +z when
// they do not span a direction. Points on a line get the minimum-norm slope (along the line).
Eigen::Vector3d planeNormal(const std::vector<Eigen::Vector3d>& pts) {
  if (pts.size() < 2) return Eigen::Vector3d::UnitZ();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d d = p - mean;
    m += d.head<2>() * d.head<2>().transpose();
    rhs += d.head<2>() * d.z();
  }
  const double trace = m.trace();
  if (trace <= 1e-18) return Eigen::Vector3d::UnitZ();
  Eigen::Vector2d ab;
  const double det = m.determinant();
  if (det > 1e-9 * trace * trace) {
    ab = Eigen::Vector2d(m(1, 1) * rhs.x() - m(0, 1) * rhs.y(),
                         m(0, 0) * rhs.y() - m(0, 1) * rhs.x()) /
         det;
  } else {  // rank 1 (the points on a line): m = trace e e^T, minimum-norm solution
    const Eigen::Vector2d e =
        (m.col(0).squaredNorm() >= m.col(1).squaredNorm() ? m.col(0) : m.col(1)).normalized();
    ab = e * (e.dot(rhs) / trace);
  }
  return Eigen::Vector3d(-ab.x(), -ab.y(), 1.0).normalized();
}

}  // namespace

struct TerrainMap::Data {
  std::unique_ptr<octomap::OcTree> tree;
  double res = 0.0;
  double inv_res = 0.0;  // as OctoMap's resolution_factor: index = floor(coord * inv_res)
  int ix0 = 0, iy0 = 0, nx = 0, ny = 0;  // columns ix0..ix0+nx-1, iy0..iy0+ny-1
  int iz_bottom = 0, iz_top = 0;         // lowest bottom face and highest top face (indices)
  std::vector<int> top;                  // per column: index of the top face, or kEmpty

  // Column of (x, y); false outside the x-y extent (or non-finite).
  bool column(double x, double y, int& ix, int& iy) const {
    const double fx = std::floor(x * inv_res), fy = std::floor(y * inv_res);
    if (!(fx >= ix0 && fx < ix0 + nx && fy >= iy0 && fy < iy0 + ny)) return false;
    ix = static_cast<int>(fx);
    iy = static_cast<int>(fy);
    return true;
  }
  int topAt(int ix, int iy) const { return top[std::size_t(iy - iy0) * nx + (ix - ix0)]; }

  // The extent and the height field from the occupied leaves (voxels and pruned blocks alike);
  // `what` names the source in errors.
  static std::shared_ptr<const Data> fromTree(std::unique_ptr<octomap::OcTree> tree,
                                              const std::string& what);
};

std::shared_ptr<const TerrainMap::Data> TerrainMap::Data::fromTree(
    std::unique_ptr<octomap::OcTree> tree, const std::string& what) {
  auto d = std::make_shared<Data>();
  d->res = tree->getResolution();
  d->inv_res = 1.0 / d->res;
  const int k0 = tree->coordToKey(0.5 * d->res);  // the key of voxel index 0
  const unsigned depth = tree->getTreeDepth();
  struct Block {
    int lo[3], n;
  };
  std::vector<Block> blocks;
  int lo[3] = {INT_MAX, INT_MAX, INT_MAX}, hi[3] = {INT_MIN, INT_MIN, INT_MIN};
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    const int n = 1 << (depth - it.getDepth());
    Block b{{0, 0, 0}, n};
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = (static_cast<int>(it.getKey()[k]) & ~(n - 1)) - k0;
      lo[k] = std::min(lo[k], b.lo[k]);
      hi[k] = std::max(hi[k], b.lo[k] + n - 1);
    }
    blocks.push_back(b);
  }
  if (blocks.empty())
    throw scenario::ScenarioError(what + ": the terrain octree has no occupied voxel");
  const double columns = (double(hi[0]) - lo[0] + 1) * (double(hi[1]) - lo[1] + 1);
  if (columns > kMaxColumns)
    throw scenario::ScenarioError(what + ": the terrain octree spans " + num(columns) +
                                  " voxel columns, more than " + num(kMaxColumns));
  d->ix0 = lo[0];
  d->iy0 = lo[1];
  d->nx = hi[0] - lo[0] + 1;
  d->ny = hi[1] - lo[1] + 1;
  d->iz_bottom = lo[2];
  d->iz_top = hi[2] + 1;
  d->top.assign(std::size_t(d->nx) * d->ny, kEmpty);
  for (const Block& b : blocks) {
    const int face = b.lo[2] + b.n;
    for (int iy = b.lo[1]; iy < b.lo[1] + b.n; ++iy) {
      int* row = &d->top[std::size_t(iy - d->iy0) * d->nx];
      for (int ix = b.lo[0]; ix < b.lo[0] + b.n; ++ix)
        row[ix - d->ix0] = std::max(row[ix - d->ix0], face);
    }
  }
  d->tree = std::move(tree);
  return d;
}

namespace {

std::string resolvePath(const std::string& text, const std::string& dir) {
  fs::path p(text);
  if (p.is_relative()) p = fs::path(dir) / p;
  return fs::weakly_canonical(fs::absolute(p)).string();
}

}  // namespace

TerrainSettings parseTerrainSettings(const config::Node& node, const std::string& dir) {
  auto fail = [&](const std::string& key, const std::string& what) {
    if (key.empty()) node.fail(what);
    node.fail(key, what);
  };
  TerrainSettings s;
  if (node.isNull()) return s;
  if (!node.isMap()) fail("", "'" + node.dump() + "' is not a map");
  node.onlyKeys({"min", "max", "resolution", "bt_file", "save_bt"});
  auto vec3 = [&](const std::string& key, Eigen::Vector3d& v) {
    const config::Node n = node[key];
    if (n.isNull()) return;
    if (!n.isList() || n.size() != 3)
      fail(key, "'" + n.dump() + "' is not a list of 3 numbers [x, y, z]");
    for (int i = 0; i < 3; ++i) v[i] = n[static_cast<std::size_t>(i)].number();
  };
  auto path = [&](const std::string& key) -> std::string {
    const config::Node n = node[key];
    if (n.isNull()) return {};
    if (!n.isScalar()) fail(key, "'" + n.dump() + "' is not a path");
    const std::string text = n.text();
    if (text.empty()) return {};
    return resolvePath(text, dir);
  };
  vec3("min", s.min);
  vec3("max", s.max);
  if (const config::Node r = node["resolution"]; !r.isNull()) {
    s.resolution = r.number();
    if (s.resolution <= 0.0) fail("resolution", "value " + r.dump() + " must be > 0");
  }
  checkSettings(s, fail);
  s.bt_file = path("bt_file");
  if (!s.bt_file.empty() && !fs::is_regular_file(s.bt_file))
    fail("bt_file", "no file '" + s.bt_file + "'");
  s.save_bt = path("save_bt");
  return s;
}

TerrainMap::TerrainMap(std::shared_ptr<const Data> data) : d_(std::move(data)) {}

TerrainMap TerrainMap::build(const TerrainSettings& settings,
                             const std::vector<scenario::ScenarioBody>& bodies) {
  if (!settings.bt_file.empty()) {
    TerrainMap map = load(settings.bt_file);
    if (!settings.save_bt.empty()) map.save(settings.save_bt);
    return map;
  }
  checkSettings(settings, [](const std::string& key, const std::string& what) {
    throw scenario::ScenarioError("terrain settings: " + key + ": " + what);
  });
  const double r = settings.resolution;
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = firstCentreAtOrAbove(settings.min[k], r);
    hi[k] = lastCentreAtOrBelow(settings.max[k], r);
  }
  if (lo[0] > hi[0] || lo[1] > hi[1])
    throw scenario::ScenarioError("terrain settings: the extent " + vec(settings.min) + " - " +
                                  vec(settings.max) + " holds no voxel column at resolution " +
                                  num(r));

  auto tree = std::make_unique<octomap::OcTree>(r);
  const float occupied = tree->getClampingThresMaxLog();
  const int k0 = tree->coordToKey(0.5 * r);
  auto set = [&](int ix, int iy, int iz) {
    tree->setNodeValue(octomap::OcTreeKey(static_cast<octomap::key_type>(k0 + ix),
                                          static_cast<octomap::key_type>(k0 + iy),
                                          static_cast<octomap::key_type>(k0 + iz)),
                       occupied, true);
  };

  // The ground: voxel layers -2 and -1 (z in [-2r, 0]) under every column.
  for (int iz = -2; iz <= -1; ++iz)
    for (int iy = lo[1]; iy <= hi[1]; ++iy)
      for (int ix = lo[0]; ix <= hi[0]; ++ix) set(ix, iy, iz);

  for (const scenario::ScenarioBody& b : bodies) {
    const std::string who = "terrain: body '" + b.name + "'";
    if (!b.size.allFinite() || !(b.size.minCoeff() > 0.0))
      throw scenario::ScenarioError(who + ": size " + vec(b.size) + " must be finite and > 0");
    if (!b.position.allFinite())
      throw scenario::ScenarioError(who + ": position " + vec(b.position) + " is not finite");
    if (!b.orientation.coeffs().allFinite() || !(b.orientation.norm() > 1e-12))
      throw scenario::ScenarioError(who + ": the orientation is not a rotation");
    const Eigen::Matrix3d rot = b.orientation.normalized().toRotationMatrix();
    const Eigen::Vector3d half = 0.5 * b.size;
    const Eigen::Vector3d reach = rot.cwiseAbs() * half;  // half sizes of the world-aligned box
    int blo[3], bhi[3];
    bool empty = false;
    for (int k = 0; k < 3; ++k) {
      blo[k] = std::max(lo[k], firstCentreAtOrAbove(b.position[k] - reach[k] - kSlack, r));
      bhi[k] = std::min(hi[k], lastCentreAtOrBelow(b.position[k] + reach[k] + kSlack, r));
      empty = empty || blo[k] > bhi[k];
    }
    if (empty) continue;
    const Eigen::Array3d limit = half.array() + kSlack;
    for (int iz = blo[2]; iz <= bhi[2]; ++iz)
      for (int iy = blo[1]; iy <= bhi[1]; ++iy)
        for (int ix = blo[0]; ix <= bhi[0]; ++ix) {
          const Eigen::Vector3d centre((ix + 0.5) * r, (iy + 0.5) * r, (iz + 0.5) * r);
          const Eigen::Vector3d local = rot.transpose() * (centre - b.position);
          if ((local.array().abs() <= limit).all()) set(ix, iy, iz);
        }
  }
  tree->updateInnerOccupancy();
  tree->prune();

  TerrainMap map(Data::fromTree(std::move(tree), "terrain"));
  if (!settings.save_bt.empty()) map.save(settings.save_bt);
  return map;
}

TerrainMap TerrainMap::load(const std::string& bt_path) {
  std::error_code ec;
  if (!fs::is_regular_file(bt_path, ec))
    throw scenario::ScenarioError(bt_path + ": no such terrain file");
  std::ifstream in(bt_path, std::ios_base::binary);
  if (!in) throw scenario::ScenarioError(bt_path + ": cannot open the terrain file");
  auto tree = std::make_unique<octomap::OcTree>(0.1);  // readBinary sets the file's resolution
  bool ok = false;
  try {
    ok = tree->readBinary(in);
  } catch (const std::exception& e) {
    throw scenario::ScenarioError(bt_path + ": not an OctoMap binary tree (" + e.what() + ")");
  }
  if (!ok) throw scenario::ScenarioError(bt_path + ": not an OctoMap binary tree (.bt)");
  const double r = tree->getResolution();
  if (!std::isfinite(r) || r <= 0.0)
    throw scenario::ScenarioError(bt_path + ": bad octree resolution " + num(r));
  return TerrainMap(Data::fromTree(std::move(tree), bt_path));
}

void TerrainMap::save(const std::string& bt_path) const {
  if (!d_) throw scenario::ScenarioError(bt_path + ": cannot save an empty terrain map");
  std::ofstream out(bt_path, std::ios_base::binary | std::ios_base::trunc);
  if (!out) throw scenario::ScenarioError(bt_path + ": cannot open for writing the terrain octree");
  const bool ok = d_->tree->writeBinaryConst(out);
  out.close();
  if (!ok || !out) throw scenario::ScenarioError(bt_path + ": writing the terrain octree failed");
}

double TerrainMap::resolution() const {
  return d_ ? d_->res : 0.0;
}

Eigen::Vector3d TerrainMap::extentMin() const {
  if (!d_) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d(d_->ix0, d_->iy0, d_->iz_bottom) * d_->res;
}

Eigen::Vector3d TerrainMap::extentMax() const {
  if (!d_) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d(d_->ix0 + d_->nx, d_->iy0 + d_->ny, d_->iz_top) * d_->res;
}

const octomap::OcTree* TerrainMap::octree() const {
  return d_ ? d_->tree.get() : nullptr;
}

bool TerrainMap::surfaceAt(double x, double y, Surface& out) const {
  if (!d_) return false;
  int ix = 0, iy = 0;
  if (!d_->column(x, y, ix, iy)) return false;
  const int face = d_->topAt(ix, iy);
  if (face == kEmpty) return false;
  std::vector<Eigen::Vector3d> pts;
  const int w = std::max(2, static_cast<int>(std::lround(kNormalWindow * d_->inv_res)));
  pts.reserve(std::size_t(2 * w + 1) * (2 * w + 1));
  const int jx0 = std::max(ix - w, d_->ix0), jx1 = std::min(ix + w, d_->ix0 + d_->nx - 1);
  const int jy0 = std::max(iy - w, d_->iy0), jy1 = std::min(iy + w, d_->iy0 + d_->ny - 1);
  for (int jy = jy0; jy <= jy1; ++jy)
    for (int jx = jx0; jx <= jx1; ++jx) {
      const int f = d_->topAt(jx, jy);
      if (f != kEmpty) pts.emplace_back((jx + 0.5) * d_->res, (jy + 0.5) * d_->res, f * d_->res);
    }
  out.height = face * d_->res;
  out.normal = planeNormal(pts);
  return true;
}

bool TerrainMap::supportAt(double x, double y, double yaw, double hx, double hy, Support& out,
                           double tolerance) const {
  if (!std::isfinite(hx) || !std::isfinite(hy) || hx < 0.0 || hy < 0.0)
    throw std::invalid_argument("TerrainMap::supportAt: half sizes (" + num(hx) + ", " + num(hy) +
                                ") must be finite and >= 0");
  if (!std::isfinite(tolerance) || tolerance < 0.0)
    throw std::invalid_argument("TerrainMap::supportAt: tolerance " + num(tolerance) +
                                " must be finite and >= 0");
  if (!d_) return false;
  auto count = [&](double h) {
    if (h <= 0.0) return 1;
    const double n = std::ceil(2.0 * h * d_->inv_res - kSlack) + 1.0;
    return static_cast<int>(std::clamp(n, 2.0, double(kMaxSamplesPerAxis)));
  };
  const int nu = count(hx), nv = count(hy);
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(std::size_t(nu) * nv);
  int fmin = INT_MAX, fmax = INT_MIN;
  for (int j = 0; j < nv; ++j) {
    const double v = nv == 1 ? 0.0 : -hy + 2.0 * hy * j / (nv - 1);
    for (int i = 0; i < nu; ++i) {
      const double u = nu == 1 ? 0.0 : -hx + 2.0 * hx * i / (nu - 1);
      const double px = x + c * u - s * v, py = y + s * u + c * v;
      int ix = 0, iy = 0;
      if (!d_->column(px, py, ix, iy)) return false;
      const int f = d_->topAt(ix, iy);
      if (f == kEmpty) return false;
      fmin = std::min(fmin, f);
      fmax = std::max(fmax, f);
      pts.emplace_back(px, py, f * d_->res);
    }
  }
  out.height = fmax * d_->res;
  out.height_spread = (fmax - fmin) * d_->res;
  out.flat = out.height_spread <= tolerance + kSlack;
  out.normal = planeNormal(pts);
  return true;
}

}  // namespace passid::planning
