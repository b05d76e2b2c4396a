#include "tensegrone/roadmap/surface_grid.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrone::roadmap {
namespace {
/// Cells about this wide (m), at most kMaxCells per side: a city top is 1-8 m wide.
constexpr double kCell = 4.0;
constexpr int kMaxCells = 1024;
}  // namespace

SurfaceGrid::SurfaceGrid(const world::World& world, double margin) {
  const std::vector<world::Surface>& surfaces = world.surfaces();
  const Aabb& b = world.bounds();
  bool any = false;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    if (surfaces[i].id == kGround) {
      ground_ = static_cast<int>(i);
    } else {
      any = true;
    }
  }
  if (!any) return;
  origin_ = b.min.head<2>();
  const Vec2 size = (b.max - b.min).head<2>();
  const double cell = std::max({kCell, size.x() / kMaxCells, size.y() / kMaxCells});
  inv_cell_ = 1.0 / cell;
  cells_x_ = std::max(1, static_cast<int>(std::ceil(size.x() * inv_cell_)));
  cells_y_ = std::max(1, static_cast<int>(std::ceil(size.y() * inv_cell_)));
  const std::size_t cells = static_cast<std::size_t>(cells_x_) * cells_y_;
  // Counting pass, then the entries in surface order (so each cell's list is ascending).
  start_.assign(cells + 1, 0);
  const auto cover = [&](const world::Surface& s, auto&& visit) {
    const int x0 = column(s.box.min.x() - margin), x1 = column(s.box.max.x() + margin);
    const int y0 = row(s.box.min.y() - margin), y1 = row(s.box.max.y() + margin);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) visit(static_cast<std::size_t>(y) * cells_x_ + x);
  };
  for (const world::Surface& s : surfaces)
    if (s.id != kGround) cover(s, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  entries_.resize(start_[cells]);
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < surfaces.size(); ++i)
    if (surfaces[i].id != kGround)
      cover(surfaces[i],
            [&](std::size_t c) { entries_[next[c]++] = static_cast<std::uint32_t>(i); });
}

int SurfaceGrid::column(double x) const {
  const double c = std::floor((x - origin_.x()) * inv_cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cells_x_ - 1)));
}

int SurfaceGrid::row(double y) const {
  const double c = std::floor((y - origin_.y()) * inv_cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cells_y_ - 1)));
}

}  // namespace tensegrone::roadmap
