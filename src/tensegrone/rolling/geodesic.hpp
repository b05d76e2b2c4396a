#pragma once
// A clearance-aware flood fill of the ground for the body's centre (an addition to the paper): a
// grid over the world's bounds whose free cells cover every centre position that keeps `radius`
// from the footprint of each obstacle standing on the ground at least `min_top` high, and the
// octile (8-connected) distance from every free cell to the goal disc. Three uses: a lower bound on
// the centre's ground travel still needed (the reference search's heuristic), an estimate of it
// (the weighted best-first fallback), and a guide polyline for stage 1 when the request has none.
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
class Tensegrity;
}

namespace tensegrone::rolling {

class GeodesicField {
 public:
  /// Cells of `cell` m over the world's bounds in the plane. A cell is free when its centre keeps
  /// radius - cell/sqrt(2) from those footprints (footprint distance is 1-Lipschitz, so every
  /// point keeping `radius` lies in free cells only). Sources: the free cells meeting the goal
  /// disc.
  /// With `bounds_margin` > 0, a cell is free only if its centre also keeps bounds_margin -
  /// cell/sqrt(2) from the sides of the world's bounds (the bounds have no clearance). For a cover,
  /// bounds_margin = the inner radius: every valid centre keeps it, so the cover stays a bound. For
  /// the body field, the bounding radius: sufficient, not necessary (a guide, not a bound).
  ///
  /// With a `window` (the leg's region, docs/benchmarks.md "Kilometre worlds"), the cells cover
  /// only the window's part of the bounds and only the obstacles near it are kept: the field is
  /// sized by the leg, not by the world. Its sides are the grid's edges (no cell beyond them); the
  /// bounds' margin still counts from the bounds. Without one, the whole bounds.
  GeodesicField(const world::World& w, double radius, double min_top, double cell, const Vec2& goal,
                double tolerance, double bounds_margin = 0.0, const Aabb* window = nullptr);

  /// Octile distance (m) from p's cell to a source cell; +inf when p's cell is blocked or
  /// unreached.
  double gridDistance(const Vec2& p) const;
  /// A lower bound on the length of every path from p into the goal disc through the covered set:
  /// max(0, gridDistance / sqrt(2) - cell). Why: cut the path into pieces shorter than a cell; each
  /// piece meets at most a 2 x 2 block of (free) cells, any two of which are 8-neighbours at most
  /// sqrt(2) cell apart, so gridDistance <= sqrt(2) (length + cell). +inf when unreached.
  double lowerBound(const Vec2& p) const;
  /// True when p's cell is free and reaches a source.
  bool reaches(const Vec2& p) const;
  /// The descent path from p's cell to a source, string-pulled over free cells: its corner points
  /// (p and the final cell excluded). Empty when p does not reach a source.
  std::vector<Vec2> path(const Vec2& p) const;
  /// The same kind of path by A* from p's cell (octile heuristic), without the whole flood: a
  /// shortest 8-connected path, string-pulled. Empty when p does not reach a source.
  std::vector<Vec2> searchPath(const Vec2& p) const;
  double cell() const { return cell_; }

 private:
  int cellOf(const Vec2& p) const;
  Vec2 centre(int c) const;
  bool visible(const Vec2& a, const Vec2& b) const;
  void flood() const;
  bool source(int c) const;
  /// Calls f(neighbour, step length) for the 8-neighbours of cell c inside the grid.
  template <class F>
  void neighbours(int c, F&& f) const;
  std::vector<Vec2> stringPull(const Vec2& p, const std::vector<int>& cells) const;

  Vec2 origin_ = Vec2::Zero();
  double cell_ = 0.1;
  int nx_ = 0, ny_ = 0;
  Vec2 goal_ = Vec2::Zero();
  double reach_ = 0.0;  ///< a source's centre is within this of the goal
  static constexpr double kBucket = 2.0;
  bool isFree(int c) const;
  double need_ = 0.0;
  double side_need_ = -1.0;                  ///< < 0: the bounds' sides are not obstacles
  Vec2 bottom_ = Vec2::Zero();               ///< the bounds' lower corner in the plane
  Vec2 top_ = Vec2::Zero();                  ///< the bounds' upper corner in the plane
  std::vector<world::Footprint> obstacles_;  ///< standing on the ground, reaching min_top
  int bx_ = 0, by_ = 0;
  std::vector<std::vector<int>> buckets_;
  mutable std::vector<signed char> free_;  ///< -1 until first used, then 0 blocked / 1 free
  mutable std::vector<double> dist_;       ///< empty until flood()
};

/// Distance from the body's centre to its nearest hull face plane: the body contains this ball.
double innerRadius(const Tensegrity& t);

}  // namespace tensegrone::rolling
