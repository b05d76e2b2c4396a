#pragma once
// The aerial front end (paper Sec. 4.1.1-4.1.2, as Fast-Planner separates path search from the
// B-spline back end): the leg's box and collision field, the free-voxel test, guided A* and the
// longest-visible-path pruning into key points.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tensegrone/aerial/detail/leg_frame.hpp"
#include "tensegrone/aerial/guided_astar.hpp"
#include "tensegrone/aerial/trajectory_optimizer.hpp"
#include "tensegrone/aerial/voxel_grid.hpp"
#include "tensegrone/core/flat_index_map.hpp"
#include "tensegrone/world/esdf.hpp"

namespace tensegrone::aerial {

/// The leg's box: its ends, climb and descent tops and guide, grown by `margin`, and tall enough to
/// fly over whatever stands in it; clipped to the bounds.
Aabb legBox(const world::World& world, const LegFrame& f, const std::vector<Vec3>& guide,
            double margin);

/// The leg's voxels and its distance field: the lazy exact field (world::LazyDistanceField,
/// collision kEsdf), which computes only the voxels that A* and the optimizer ask about, so a leg
/// pays for its path, not for its box (an ESDF over a 20 m city leg's box cost more than the rest
/// of the leg: docs/benchmarks.md, Aerial); none for kGuided.
struct LegField {
  VoxelGrid grid;
  std::unique_ptr<world::LazyDistanceField> lazy;
  /// Signed distance to the obstacles with its gradient; empty without a field.
  DistanceField distance() const;
};

LegField makeField(const world::World& world, const Aabb& box, const LegFrame& f,
                   const AerialSettings& settings);

/// A voxel is free when its centre keeps the inflated radius from every obstacle (exact: the lazy
/// field's value at the centre, or the world's distance without a field) and from the ground, and
/// the body stays in bounds.
class FreeSpace {
 public:
  FreeSpace(const world::World& world, const LegField& field, const LegFrame& f);
  bool operator()(const Voxel& v) const;

 private:
  bool decide(const Voxel& v) const;
  const world::World& world_;
  const LegField& field_;
  const LegFrame& f_;
  mutable FlatIndexMap<std::uint8_t> cache_;  // free or not; looked up, never iterated
};

/// The reduced path with its ends replaced by the exact climb and descent tops (Sec. 4.1.2).
std::vector<Vec3> keyPoints(const VoxelGrid& grid, const FreeVoxel& free, const AstarResult& a,
                            const LegFrame& f);

/// The leg's reason for an A* failure.
std::string astarFailure(const std::string& reason);

}  // namespace tensegrone::aerial
