#pragma once
// The leg's voxel grid as the front end sees it: geometry of a flat buffer plus a free-voxel test.
#include <cmath>
#include <cstddef>
#include <functional>

#include "tensegrone/core/math.hpp"

namespace tensegrone::aerial {

using Voxel = Eigen::Vector3i;

/// Voxel (i, j, k) has its centre at origin + (i + 0.5, j + 0.5, k + 0.5) resolution (as
/// world::Esdf).
struct VoxelGrid {
  Vec3 origin = Vec3::Zero();
  double resolution = 0.2;
  Voxel dims = Voxel::Zero();

  std::size_t size() const { return static_cast<std::size_t>(dims.x()) * dims.y() * dims.z(); }
  bool inside(const Voxel& v) const {
    return (v.array() >= 0).all() && (v.array() < dims.array()).all();
  }
  std::size_t index(const Voxel& v) const {
    return (static_cast<std::size_t>(v.z()) * dims.y() + v.y()) * dims.x() + v.x();
  }
  Voxel voxelOf(const Vec3& p) const {
    const Vec3 f = (p - origin) / resolution;
    return Voxel(static_cast<int>(std::floor(f.x())), static_cast<int>(std::floor(f.y())),
                 static_cast<int>(std::floor(f.z())));
  }
  Vec3 centerOf(const Voxel& v) const {
    return origin + (v.cast<double>().array() + 0.5).matrix() * resolution;
  }
};

/// True when the body centre may be at this voxel's centre; called only for voxels inside the grid.
using FreeVoxel = std::function<bool(const Voxel&)>;

}  // namespace tensegrone::aerial
