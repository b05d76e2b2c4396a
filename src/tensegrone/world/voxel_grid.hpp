#pragma once
// The geometry of a flat voxel buffer over a box: the one voxel index maths of the ESDFs and of the
// aerial front end.
#include <cmath>
#include <cstddef>

#include "tensegrone/core/math.hpp"

namespace tensegrone::world {

/// Voxel (i, j, k) has its centre at origin + (i + 0.5, j + 0.5, k + 0.5) resolution; the flat
/// buffer runs x fastest, then y, then z.
struct VoxelGrid {
  Vec3 origin = Vec3::Zero();
  double resolution = 0.2;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();

  std::size_t size() const { return static_cast<std::size_t>(dims.x()) * dims.y() * dims.z(); }
  bool inside(const Eigen::Vector3i& v) const {
    return (v.array() >= 0).all() && (v.array() < dims.array()).all();
  }
  std::size_t index(const Eigen::Vector3i& v) const {
    return (static_cast<std::size_t>(v.z()) * dims.y() + v.y()) * dims.x() + v.x();
  }
  /// The voxel holding p (it may lie outside dims).
  Eigen::Vector3i voxelOf(const Vec3& p) const {
    const Vec3 f = (p - origin) / resolution;
    return Eigen::Vector3i(static_cast<int>(std::floor(f.x())), static_cast<int>(std::floor(f.y())),
                           static_cast<int>(std::floor(f.z())));
  }
  Vec3 centerOf(const Eigen::Vector3i& v) const {
    return origin + (v.cast<double>().array() + 0.5).matrix() * resolution;
  }
};

}  // namespace tensegrone::world
