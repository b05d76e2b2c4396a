#pragma once
// Lower bounds on the distance to the nearest obstacle, from a lazily filled grid of exact
// distances: a cheap, conservative first test before the world's exact queries.
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::roadmap {

class DistanceBounds {
 public:
  /// A grid over the world's bounds with cells of about `cell` m (coarser when the bounds would
  /// need more than `max_cells` cells). Keeps a reference to `world`.
  DistanceBounds(const world::World& world, double cell, double reach, std::size_t max_cells);

  /// A lower bound on the distance from p to every obstacle (ignoring none), at most `reach`
  /// minus half a cell diagonal; 0 outside the bounds. The exact distance at the centre of p's
  /// cell is computed once, on first use, then stored: the bound is a pure function of p.
  double lowerBound(const Vec3& p) const;

 private:
  const world::World& world_;
  Vec3 origin_;
  double cell_ = 1.0;
  double half_diagonal_ = 0.0;
  double reach_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  mutable std::vector<float> centre_distance_;  ///< negative: not computed yet
};

}  // namespace tensegrone::roadmap
