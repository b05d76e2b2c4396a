#include "tensegrone/io/map_read.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/detail/map_header.hpp"
#include "tensegrone/io/detail/map_readers.hpp"
#include "tensegrone/io/files.hpp"
#ifdef TENSEGRONE_HAVE_OCTOMAP
#include <octomap/OcTree.h>
#endif

namespace tensegrone::io {
namespace {

MapFormat octomapFormatOf(const std::string& path) {
  const MapFormat format = mapFormatOf(path);
  if (format != MapFormat::kOctomapBinary && format != MapFormat::kOctomapFull)
    detail::LineCursor::failAt(path, 0, "an OctoMap is written as .bt or .ot");
  return format;
}

#ifdef TENSEGRONE_HAVE_OCTOMAP
void saveOctree(const std::string& path, MapFormat format, octomap::OcTree& tree) {
  std::ostringstream out;
  bool ok = format == MapFormat::kOctomapBinary ? tree.writeBinary(out) : tree.write(out);
  if (!ok) detail::LineCursor::failAt(path, 0, "OctoMap could not write the tree");
  writeFileAtomically(path, out.str());
}

// An OcTree built from the root down: OctoMap's own setters reach only the deepest level.
class TopDownTree : public octomap::OcTree {
 public:
  using octomap::OcTree::OcTree;
  octomap::OcTreeNode* makeRoot() {
    if (root == nullptr) {
      root = new octomap::OcTreeNode();
      ++tree_size;
    }
    return root;
  }
};

constexpr int kOctreeDepth = 16;  // OctoMap's: cells of the resolution at depth 16

// A node of the tree being built, created only when something known goes under it (an inner node
// left without children would be written as a leaf).
struct PendingNode {
  PendingNode* up;
  octomap::OcTreeNode* node;
  unsigned int index;  // in up's children
};

octomap::OcTreeNode* ensureNode(TopDownTree& tree, PendingNode& p) {
  if (p.node == nullptr) p.node = tree.createNodeChild(ensureNode(tree, *p.up), p.index);
  return p.node;
}

// Fills self (the cube of side `side` at `lo`) with its children.
void buildOctant(TopDownTree& tree, PendingNode& self, const Vec3& lo, double side, int depth,
                 const Aabb& region,
                 const std::function<OctantState(const Vec3&, const Vec3&)>& classify) {
  static const float kFree = octomap::logodds(0.12), kOccupied = octomap::logodds(0.97);
  const double half = 0.5 * side;
  for (unsigned int c = 0; c < 8; ++c) {
    const Vec3 clo = lo + half * Vec3(c & 1 ? 1 : 0, c & 2 ? 1 : 0, c & 4 ? 1 : 0);
    const Vec3 chi = clo + Vec3::Constant(half);
    if ((chi.array() <= region.min.array()).any() || (clo.array() >= region.max.array()).any())
      continue;
    OctantState st = classify(clo, chi);
    if (st == OctantState::kUnknown) continue;
    if (st == OctantState::kMixed && depth + 1 == kOctreeDepth) st = OctantState::kOccupied;
    if (st != OctantState::kMixed) {
      tree.createNodeChild(ensureNode(tree, self), c)
          ->setLogOdds(st == OctantState::kOccupied ? kOccupied : kFree);
      continue;
    }
    PendingNode child{&self, nullptr, c};
    buildOctant(tree, child, clo, half, depth + 1, region, classify);
    if (child.node != nullptr && !tree.pruneNode(child.node)) child.node->updateOccupancyChildren();
  }
}
#endif

std::string lowerExtension(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext;
}

void appendFloat(std::string& s, float v) {
  char b[4];
  std::memcpy(b, &v, 4);
  s.append(b, 4);
}

std::string numberText(double v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}

}  // namespace

bool haveOctomap() {
#ifdef TENSEGRONE_HAVE_OCTOMAP
  return true;
#else
  return false;
#endif
}

MapFormat mapFormatOf(const std::string& path) {
  std::string ext = lowerExtension(path);
  if (ext == "bt") return MapFormat::kOctomapBinary;
  if (ext == "ot") return MapFormat::kOctomapFull;
  if (ext == "pcd") return MapFormat::kPcd;
  if (ext == "ply") return MapFormat::kPly;
  if (ext == "xyz" || ext == "txt") return MapFormat::kXyz;
  detail::LineCursor::failAt(path, 0,
                             "not a map file: expected .bt, .ot, .pcd, .ply, .xyz or .txt");
}

MapData parseMap(const std::string& bytes, MapFormat format, const std::string& name) {
  MapData out;
  out.format = format;
  out.file = name;
  if (bytes.empty()) detail::LineCursor::failAt(name, 0, "the map file is empty");
  switch (format) {
    case MapFormat::kOctomapBinary:
      detail::parseOctomap(bytes, true, name, out);
      break;
    case MapFormat::kOctomapFull:
      detail::parseOctomap(bytes, false, name, out);
      break;
    case MapFormat::kPcd:
      detail::parsePcd(bytes, name, out);
      break;
    case MapFormat::kPly:
      detail::parsePly(bytes, name, out);
      break;
    case MapFormat::kXyz:
      detail::parseXyz(bytes, name, out);
      break;
  }
  if (out.isCloud() && out.points.empty())
    detail::LineCursor::failAt(name, 0, "the cloud holds no finite point");
  if (!out.isCloud() && out.cells.empty())
    detail::LineCursor::failAt(name, 0, "the octree holds no known cell");
  return out;
}

MapData readMapFile(const std::string& path) {
  MapFormat format = mapFormatOf(path);
  std::string bytes;
  std::string wrong = tryReadFile(path, kMaxMapBytes, bytes);
  if (!wrong.empty()) detail::LineCursor::failAt(path, 0, "the map file " + wrong);
  return parseMap(bytes, format, path);
}

std::string formatPointCloud(const std::vector<Vec3>& points, MapFormat format,
                             CloudEncoding encoding) {
  bool binary = encoding == CloudEncoding::kBinary && format != MapFormat::kXyz;
  std::string n = std::to_string(points.size()), s;
  if (format == MapFormat::kPcd) {
    s = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F "
        "F F\n"
        "COUNT 1 1 1\nWIDTH " +
        n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " +
        (binary ? "binary\n" : "ascii\n");
  } else if (format == MapFormat::kPly) {
    s = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
        " 1.0\nelement vertex " + n +
        "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  } else if (format != MapFormat::kXyz) {
    throw InternalError("formatPointCloud: not a cloud format");
  }
  for (const Vec3& p : points) {
    if (binary) {
      for (int k = 0; k < 3; ++k) appendFloat(s, static_cast<float>(p[k]));
    } else {
      s += numberText(p.x()) + " " + numberText(p.y()) + " " + numberText(p.z()) + "\n";
    }
  }
  return s;
}

void writePointCloud(const std::string& path, const std::vector<Vec3>& points,
                     CloudEncoding encoding) {
  MapFormat format = mapFormatOf(path);
  if (!MapData{format, "", {}, 0.0, {}}.isCloud())
    detail::LineCursor::failAt(path, 0, "a point cloud is written as .pcd, .ply, .xyz or .txt");
  writeFileAtomically(path, formatPointCloud(points, format, encoding));
}

void writeOctomap(const std::string& path, const std::vector<MapCell>& cells, double resolution) {
  const MapFormat format = octomapFormatOf(path);
#ifdef TENSEGRONE_HAVE_OCTOMAP
  octomap::OcTree tree(resolution);
  for (const MapCell& c : cells) {
    // A cell of side 2^k * resolution is set leaf by leaf; OctoMap prunes them back when it can.
    int n = std::max(1, static_cast<int>(std::lround(c.size / resolution)));
    float value = octomap::logodds(std::clamp(c.occupancy, 0.001, 0.999));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          Vec3 p = c.center + resolution * (Vec3(i, j, k) - Vec3::Constant((n - 1) / 2.0));
          tree.setNodeValue(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                             static_cast<float>(p.z())),
                            value, true);
        }
  }
  tree.updateInnerOccupancy();
  saveOctree(path, format, tree);
#else
  (void)format;
  (void)cells;
  (void)resolution;
  detail::LineCursor::failAt(path, 0, "this tensegrone was built without OctoMap (liboctomap-dev)");
#endif
}

void writeOctomap(const std::string& path, double resolution, const Aabb& region,
                  const std::function<OctantState(const Vec3& lo, const Vec3& hi)>& classify) {
  const MapFormat format = octomapFormatOf(path);
#ifdef TENSEGRONE_HAVE_OCTOMAP
  TopDownTree tree(resolution);
  // The root's cube: OctoMap's keys put the origin at the middle of its 2^16 cells per axis.
  const double side = resolution * static_cast<double>(1 << kOctreeDepth);
  octomap::OcTreeNode* root = tree.makeRoot();
  PendingNode top{nullptr, root, 0};
  buildOctant(tree, top, Vec3::Constant(-0.5 * side), side, 0, region, classify);
  if (!tree.nodeHasChildren(root))
    detail::LineCursor::failAt(path, 0, "the map holds no known cell");
  root->updateOccupancyChildren();
  saveOctree(path, format, tree);
#else
  (void)format;
  (void)resolution;
  (void)region;
  (void)classify;
  detail::LineCursor::failAt(path, 0, "this tensegrone was built without OctoMap (liboctomap-dev)");
#endif
}

}  // namespace tensegrone::io
