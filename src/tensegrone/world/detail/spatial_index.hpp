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

/// One obstacle as listed in one cell: its box inline (the hot loop reads only the cell's own
/// entries) and where the cell lies in the obstacle's range, for isCanonical.
struct CellEntry {
  Aabb box;
  int k = 0;
  std::uint8_t edges = 0;  ///< kFirstI | kLastI | kFirstJ | kLastJ: the cell is on that edge
  static constexpr std::uint8_t kFirstI = 1, kLastI = 2, kFirstJ = 4, kLastJ = 8;
  /// True when this cell is the obstacle's range cell nearest to the query cell (qi, qj), given
  /// this cell (i, j): each obstacle is then met once per query.
  bool canonical(int i, int j, int qi, int qj) const {
    const bool ok_i = qi == i || (qi < i ? (edges & kFirstI) : (edges & kLastI));
    const bool ok_j = qj == j || (qj < j ? (edges & kFirstJ) : (edges & kLastJ));
    return ok_i && ok_j;
  }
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
  const CellEntry* begin(int i, int j) const { return items_.data() + start_[cellIndex(i, j)]; }
  const CellEntry* end(int i, int j) const { return items_.data() + start_[cellIndex(i, j) + 1]; }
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
  std::vector<CellEntry> items_;
};

/// Distance from p to the box (0 inside).
double distanceToBox(const Aabb& b, const Vec3& p);

}  // namespace tensegrone::world::detail
