#include "tensegrone/world/detail/spatial_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tensegrone::world::detail {

SpatialIndex::SpatialIndex(const std::vector<Aabb>& boxes, const Aabb& extent) : boxes_(boxes) {
  if (boxes_.empty()) return;
  origin_ = extent.min.head<2>();
  const Vec2 size = (extent.max - extent.min).head<2>().cwiseMax(1e-9);
  // About one obstacle per cell, capped so a pathological extent cannot allocate without bound.
  cell_ = std::sqrt(size.x() * size.y() / static_cast<double>(boxes_.size()));
  const double max_cells = 4.0 * static_cast<double>(boxes_.size()) + 64.0;
  while (std::ceil(size.x() / cell_) * std::ceil(size.y() / cell_) > max_cells) cell_ *= 1.25;
  nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_)));
  ranges_.reserve(boxes_.size());
  std::vector<std::uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (const Aabb& b : boxes_) {
    ranges_.push_back(rangeOf(b.min.head<2>(), b.max.head<2>()));
    const CellRange& r = ranges_.back();
    for (int j = r.j0; j <= r.j1; ++j)
      for (int i = r.i0; i <= r.i1; ++i) ++count[cellIndex(i, j) + 1];
  }
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  start_ = count;
  items_.resize(start_.back());
  for (int k = 0; k < static_cast<int>(boxes_.size()); ++k) {
    const CellRange& r = ranges_[k];
    for (int j = r.j0; j <= r.j1; ++j) {
      for (int i = r.i0; i <= r.i1; ++i) {
        CellEntry& e = items_[count[cellIndex(i, j)]++];
        e.box = boxes_[k];
        e.k = k;
        e.edges = (i == r.i0 ? CellEntry::kFirstI : 0) | (i == r.i1 ? CellEntry::kLastI : 0) |
                  (j == r.j0 ? CellEntry::kFirstJ : 0) | (j == r.j1 ? CellEntry::kLastJ : 0);
      }
    }
  }
}

namespace {
/// floor(x) clamped to [0, n - 1]: clamping first, truncation is the floor (no libm call).
int clampedFloor(double x, int n) { return static_cast<int>(std::clamp(x, 0.0, n - 1.0)); }
}  // namespace

Eigen::Vector2i SpatialIndex::cellOf(const Vec2& xy) const {
  const Vec2 c = (xy - origin_) / cell_;
  return {clampedFloor(c.x(), nx_), clampedFloor(c.y(), ny_)};
}

CellRange SpatialIndex::rangeOf(const Vec2& lo, const Vec2& hi) const {
  CellRange r;
  if (boxes_.empty()) return r;
  const Vec2 a = (lo - origin_) / cell_, b = (hi - origin_) / cell_;
  if (b.x() < 0.0 || b.y() < 0.0 || a.x() > nx_ || a.y() > ny_) return r;
  r.i0 = clampedFloor(a.x(), nx_);
  r.i1 = clampedFloor(b.x(), nx_);
  r.j0 = clampedFloor(a.y(), ny_);
  r.j1 = clampedFloor(b.y(), ny_);
  return r;
}

double SpatialIndex::ringLowerBound(const Vec2& p, int ci, int cj, int r) const {
  // Cells beyond the block exist only on the sides where the block stops inside the grid.
  double lb = std::numeric_limits<double>::infinity();
  if (ci - r > 0) lb = std::min(lb, p.x() - (origin_.x() + (ci - r) * cell_));
  if (ci + r < nx_ - 1) lb = std::min(lb, origin_.x() + (ci + r + 1) * cell_ - p.x());
  if (cj - r > 0) lb = std::min(lb, p.y() - (origin_.y() + (cj - r) * cell_));
  if (cj + r < ny_ - 1) lb = std::min(lb, origin_.y() + (cj + r + 1) * cell_ - p.y());
  return std::max(lb, 0.0);
}

double distanceToBox(const Aabb& b, const Vec3& p) {
  const Vec3 d = (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0);
  return d.norm();
}

}  // namespace tensegrone::world::detail
