#pragma once
// A map file as read (docs/maps.md): a point cloud, or an octree's known leaves. Plain data: io
// reads it, world builds an occupancy map from it.
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone {

enum class MapFormat { kOctomapBinary, kOctomapFull, kPcd, kPly, kXyz };

/// One known leaf of an octree: a cube of side `size` (the resolution times a power of two).
struct MapCell {
  Vec3 center = Vec3::Zero();
  double size = 0.0;
  double occupancy = 0.0;  ///< probability in [0, 1]; a .bt file knows only its clamping values
};

struct MapData {
  MapFormat format = MapFormat::kXyz;
  std::string file;            ///< as named, for messages
  std::vector<Vec3> points;    ///< clouds: every finite point, in the file's order
  double resolution = 0.0;     ///< octrees: the leaf size at the deepest level
  std::vector<MapCell> cells;  ///< octrees: every known leaf (free and occupied)
  bool isCloud() const {
    return format != MapFormat::kOctomapBinary && format != MapFormat::kOctomapFull;
  }
};

}  // namespace tensegrone
