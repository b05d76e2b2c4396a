#pragma once
// Internal: a uniform grid over xy of obstacle bounding boxes (not part of the contract).
// The cell size follows the obstacle density (about one obstacle per cell), so at equal density a
// query visits the same number of cells and obstacles whatever the world's size.
#include <cstdint>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone::world::detail {

/// Inclusive cell index ranges.
struct CellRange {
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
};

class SpatialIndex {
 public:
  SpatialIndex() = default;
  /// @pre boxes lie inside `extent` in xy (the caller grows it to cover them).
  SpatialIndex(const std::vector<Aabb>& boxes, const Aabb& extent);

  bool empty() const { return boxes_.empty(); }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cellSize() const { return cell_; }
  /// The cell holding xy, clamped to the grid.
  Eigen::Vector2i cellOf(const Vec2& xy) const;
  /// Cells met by the xy rectangle [lo, hi] (empty range when it misses the grid).
  CellRange rangeOf(const Vec2& lo, const Vec2& hi) const;
  /// Obstacles listed in cell (i, j).
  const int* begin(int i, int j) const { return items_.data() + start_[cellIndex(i, j)]; }
  const int* end(int i, int j) const { return items_.data() + start_[cellIndex(i, j) + 1]; }
  /// Each obstacle is reported once per query: only in the first cell of its range that the query
  /// meets, the range's cell nearest (i, j) in each axis.
  bool isCanonical(int k, int i, int j, int qi, int qj) const;
  const Aabb& box(int k) const { return boxes_[k]; }
  const CellRange& range(int k) const { return ranges_[k]; }
  /// Lower bound of the xy distance from p to any cell outside the block of radius r around (ci,
  /// cj).
  double ringLowerBound(const Vec2& p, int ci, int cj, int r) const;

 private:
  std::size_t cellIndex(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + i; }
  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<Aabb> boxes_;
  std::vector<CellRange> ranges_;
  std::vector<std::uint32_t> start_;  ///< CSR offsets, nx*ny + 1
  std::vector<int> items_;
};

/// Distance from p to the box (0 inside).
double distanceToBox(const Aabb& b, const Vec3& p);

}  // namespace tensegrone::world::detail
