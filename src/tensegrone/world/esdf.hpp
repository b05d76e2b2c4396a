#pragma once
// Voxel occupancy rasterized from the exact shapes, and an exact Euclidean signed distance field by
// the separable linear-time transform of Felzenszwalb and Huttenlocher.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/world/voxel_grid.hpp"

namespace tensegrone::world {

class World;

/// A flat voxel buffer over a box (its geometry a VoxelGrid). Sign convention: a free voxel holds
/// the distance from its centre to the nearest occupied centre
/// (>= res); an occupied voxel holds minus the distance to the nearest free centre (<= -res). With
/// no occupied voxel every value is +infinity; with no free voxel, -infinity. The region is covered
/// by ceil(size / res) voxels per axis (at least one), so the grid may overhang region.max by <
/// res.
class Esdf {
 public:
  Esdf() = default;
  /// Rasterizes obstacles (a voxel is occupied when its centre lies inside an obstacle) over
  /// `region` at `resolution`, then computes the signed distance of every voxel centre (metres;
  /// negative inside). Ground and bounds are not obstacles here. `stop` is polled between obstacles
  /// and between slabs of the transform: when it fires the build stops and complete() is false (the
  /// distances are then meaningless). @pre resolution > 0
  Esdf(const World& world, const Aabb& region, double resolution,
       const Termination& stop = Termination());
  /// From an occupancy buffer (x fastest, then y, then z), for tests and other sources.
  static Esdf fromOccupancy(const Vec3& origin, double resolution, const Eigen::Vector3i& dims,
                            const std::vector<std::uint8_t>& occupied);

  const VoxelGrid& grid() const { return grid_; }
  const Eigen::Vector3i& dims() const { return grid_.dims; }
  const Vec3& origin() const { return grid_.origin; }
  double resolution() const { return grid_.resolution; }
  std::size_t voxelCount() const { return dist_.size(); }
  /// False when the build was cut short by its Termination.
  bool complete() const { return complete_; }
  std::size_t index(int i, int j, int k) const { return grid_.index({i, j, k}); }
  bool inside(const Eigen::Vector3i& v) const { return grid_.inside(v); }
  Eigen::Vector3i voxelOf(const Vec3& p) const { return grid_.voxelOf(p); }
  Vec3 centerOf(const Eigen::Vector3i& v) const { return grid_.centerOf(v); }
  bool occupied(const Eigen::Vector3i& v) const { return occ_[grid_.index(v)] != 0; }
  /// Signed distance at a voxel centre.
  double voxelDistance(const Eigen::Vector3i& v) const { return dist_[grid_.index(v)]; }
  /// Trilinear interpolation of the distance between voxel centres (p clamped to the centres' box;
  /// the gradient is 0 along a clamped axis) and its analytic gradient. Next to an infinite voxel
  /// (no site at all) it returns that infinity with a zero gradient.
  double distance(const Vec3& p, Vec3* gradient = nullptr) const;

 private:
  void computeDistances(const Termination& stop);
  VoxelGrid grid_{Vec3::Zero(), 1.0, Eigen::Vector3i::Zero()};
  std::vector<std::uint8_t> occ_;
  std::vector<float> dist_;
  bool complete_ = true;
};

/// The exact signed distance from voxel centres to the obstacles (World::signedDistanceUpTo, so
/// ground and bounds are not obstacles here either), each computed on its first query and capped
/// at `cap`: min(distance, cap). No build cost and memory only for the voxels asked about, for
/// boxes too large for an Esdf (a long leg asks about the voxels near its path only). Interpolated
/// like Esdf::distance. Queries fill a cache: not for concurrent use.
class LazyDistanceField {
 public:
  /// @pre resolution > 0, every dims > 0, cap > 0
  LazyDistanceField(const World& world, const Vec3& origin, double resolution,
                    const Eigen::Vector3i& dims, double cap);
  const VoxelGrid& grid() const { return grid_; }
  const Eigen::Vector3i& dims() const { return grid_.dims; }
  const Vec3& origin() const { return grid_.origin; }
  double resolution() const { return grid_.resolution; }
  double cap() const { return cap_; }
  /// Voxels computed so far.
  std::size_t computed() const { return cache_.size(); }
  /// min(signed distance at the voxel's centre, cap); v may lie outside dims.
  double voxelDistance(const Eigen::Vector3i& v) const;
  /// Trilinear interpolation between voxel centres (clamped to the grid) and its gradient.
  double distance(const Vec3& p, Vec3* gradient = nullptr) const;

 private:
  const World* world_;
  VoxelGrid grid_;
  double cap_;
  // Looked up, never iterated. Not a flat table: one measured no faster, its growth onto fresh
  // pages each leg costing page faults (docs/benchmarks.md, Aerial).
  mutable std::unordered_map<std::size_t, double> cache_;
};

}  // namespace tensegrone::world
