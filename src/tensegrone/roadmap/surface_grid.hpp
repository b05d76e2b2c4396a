#pragma once
// The rollable surfaces binned by their xy extent on a grid over the bounds: the sampler (Alg. 1)
// and the UVD check lines ask which surfaces lie near a point or a segment, and a scan of every
// surface per draw made the roadmap's cost grow with the world rather than with the trip.
#include <cstdint>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::roadmap {

class SurfaceGrid {
 public:
  /// Bins surface i of world.surfaces() (its box grown by `margin` in x and y) into every cell
  /// it meets. The ground (the whole bounds) is kept apart, not binned.
  SurfaceGrid(const world::World& world, double margin);

  /// Indices into world.surfaces(), ascending, of every surface whose grown box may hold xy (a
  /// superset: callers keep their own exact test), the ground first when it is a surface.
  template <class F>
  void forEachNear(const Vec2& xy, F&& f) const {
    if (ground_ >= 0) f(ground_);
    if (cells_x_ == 0) return;
    const int c = cellOf(xy);
    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) f(static_cast<int>(entries_[k]));
  }
  /// True when some surface but the ground, with its box grown by `margin` meeting the xy box
  /// [lo, hi], satisfies pred(surface index); each candidate may be passed more than once.
  template <class P>
  bool anyInBox(const Vec2& lo, const Vec2& hi, P&& pred) const {
    if (cells_x_ == 0) return false;
    const int x0 = column(lo.x()), x1 = column(hi.x());
    const int y0 = row(lo.y()), y1 = row(hi.y());
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const int c = y * cells_x_ + x;
        for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k)
          if (pred(static_cast<int>(entries_[k]))) return true;
      }
    return false;
  }

 private:
  int column(double x) const;
  int row(double y) const;
  int cellOf(const Vec2& xy) const { return row(xy.y()) * cells_x_ + column(xy.x()); }

  Vec2 origin_ = Vec2::Zero();
  double inv_cell_ = 1.0;
  int cells_x_ = 0, cells_y_ = 0;
  int ground_ = -1;
  std::vector<std::uint32_t> start_;    ///< cell c's entries are [start_[c], start_[c + 1])
  std::vector<std::uint32_t> entries_;  ///< surface indices, ascending within a cell
};

}  // namespace tensegrone::roadmap
