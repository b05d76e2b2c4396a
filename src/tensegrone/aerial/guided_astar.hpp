#pragma once
// Guided weighted A* on the leg's 26-connected voxel grid (paper Sec. 4.1.1, eq. 1-4).
#include <string>
#include <vector>

#include "tensegrone/aerial/voxel_grid.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/termination.hpp"

namespace tensegrone::aerial {

struct AstarSettings {
  double epsilon1 = 1.5;        ///< eq. 4: weight of h1, the distance to the goal
  double epsilon2 = 1.0;        ///< eq. 4: weight of h2, the distance to the guide polyline
  int max_expansions = 200000;  ///< work budget: voxels taken off the open list
};

struct AstarResult {
  bool found = false;
  bool truncated = false;  ///< the goal voxel was not free: the search ended at the last safe voxel
  std::string reason;      ///< why not found: "start not free", "no free path", "expansion budget",
                           ///< "time limit"
  std::vector<Voxel>
      voxels;  ///< start ... goal (or the last safe voxel), consecutive 26-neighbours
  Voxel goal = Voxel::Zero();  ///< the goal searched for (the last safe voxel when truncated)
  int expansions = 0;
};

/// Distance from p to the polyline (eq. 3); +inf for an empty polyline, |p - q| for a single point
/// q.
double distanceToPolyline(const Vec3& p, const std::vector<Vec3>& polyline);

/// When `goal` is not free, walks the straight Bresenham line from `goal` back towards `start` to
/// the first free voxel: the last safe point on the approach (Sec. 4.1.2). Returns `goal` itself
/// when it is free, and `start` when no voxel of the line is free.
Voxel lastSafeVoxel(const VoxelGrid& grid, const FreeVoxel& free, const Voxel& start,
                    const Voxel& goal);

/// f = g + eps1 h1 + eps2 h2 (eq. 4), g the travelled length (26 neighbours, metres), h1 the
/// Euclidean distance to the goal (eq. 2), h2 the distance to `guide` (eq. 3; the straight
/// start-goal segment when the guide has fewer than two points). Ties are broken by insertion
/// order, so results are deterministic. Bounded by settings.max_expansions and `stop`.
AstarResult guidedAstar(const VoxelGrid& grid, const FreeVoxel& free, const Voxel& start,
                        const Voxel& goal, const std::vector<Vec3>& guide,
                        const AstarSettings& settings, const Termination& stop);

}  // namespace tensegrone::aerial
