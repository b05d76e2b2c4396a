#pragma once
// The aerial front end (paper Sec. 4.1.1-4.1.2, as Fast-Planner separates path search from the
// B-spline back end): the leg's box and collision field, the free-voxel test, guided A* and the
// longest-visible-path pruning into key points.
#include <cstddef>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "tensegrone/aerial/detail/leg_frame.hpp"
#include "tensegrone/aerial/guided_astar.hpp"
#include "tensegrone/aerial/trajectory_optimizer.hpp"
#include "tensegrone/aerial/voxel_grid.hpp"
#include "tensegrone/world/esdf.hpp"

namespace tensegrone::aerial {

/// Above this many voxels (~70 ms to build) a leg's ESDF costs more than the rest of the leg: such
/// a leg uses the lazy exact field instead (world::LazyDistanceField), which computes only the
/// voxels that A* and the optimizer ask about, so a long leg pays for its path, not for its box.
constexpr std::size_t kMaxEsdfVoxels = std::size_t{1} << 20;

/// The leg's box: its ends, climb and descent tops and guide, grown by `margin`, and tall enough to
/// fly over whatever stands in it; clipped to the bounds.
Aabb legBox(const world::World& world, const LegFrame& f, const std::vector<Vec3>& guide,
            double margin);

/// The leg's voxels and its distance field: an ESDF over the box (collision kEsdf, up to
/// kMaxEsdfVoxels), the lazy exact field (kEsdf, a larger box) or none (kGuided).
struct LegField {
  VoxelGrid grid;
  std::unique_ptr<world::Esdf> esdf;
  std::unique_ptr<world::LazyDistanceField> lazy;
  /// False when `stop` cut the ESDF build short.
  bool complete() const { return !esdf || esdf->complete(); }
  /// Signed distance to the obstacles with its gradient; empty without a field.
  DistanceField distance() const;
};

LegField makeField(const world::World& world, const Aabb& box, const LegFrame& f,
                   const AerialSettings& settings, const Termination& stop);

/// A voxel is free when its centre keeps the inflated radius from every obstacle (the ESDF screens,
/// the exact shapes decide within its discretization band) and from the ground, and the body stays
/// in bounds.
class FreeSpace {
 public:
  FreeSpace(const world::World& world, const LegField& field, const LegFrame& f);
  bool operator()(const Voxel& v) const;

 private:
  bool decide(const Voxel& v) const;
  const world::World& world_;
  const LegField& field_;
  const LegFrame& f_;
  mutable std::unordered_map<std::size_t, bool> cache_;  // looked up, never iterated
  double band_;
};

/// The reduced path with its ends replaced by the exact climb and descent tops (Sec. 4.1.2).
std::vector<Vec3> keyPoints(const VoxelGrid& grid, const FreeVoxel& free, const AstarResult& a,
                            const LegFrame& f);

/// The leg's reason for an A* failure.
std::string astarFailure(const std::string& reason);

}  // namespace tensegrone::aerial
