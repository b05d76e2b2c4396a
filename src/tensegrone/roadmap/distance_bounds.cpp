#include "tensegrone/roadmap/distance_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "tensegrone/world/world.hpp"

namespace tensegrone::roadmap {

DistanceBounds::DistanceBounds(const world::World& world, double cell, double reach,
                               std::size_t max_cells)
    : world_(world), origin_(world.bounds().min), reach_(reach) {
  const Vec3 extent = world.bounds().max - world.bounds().min;
  cell_ = std::max(cell, std::cbrt(extent.prod() / static_cast<double>(max_cells)));
  half_diagonal_ = 0.5 * std::sqrt(3.0) * cell_;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)));
  nz_ = std::max(1, static_cast<int>(std::ceil(extent.z() / cell_)));
  centre_distance_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_, -1.0f);
}

// Every point of a cell lies within half its diagonal of the cell's centre, and the distance to
// a set is 1-Lipschitz: d(p) >= d(centre) - half diagonal.
double DistanceBounds::lowerBound(const Vec3& p) const {
  const Vec3 u = (p - origin_) / cell_;
  const int i = static_cast<int>(std::floor(u.x()));
  const int j = static_cast<int>(std::floor(u.y()));
  const int k = static_cast<int>(std::floor(u.z()));
  if (i < 0 || j < 0 || k < 0 || i >= nx_ || j >= ny_ || k >= nz_) return 0.0;
  float& d = centre_distance_[(static_cast<std::size_t>(k) * ny_ + j) * nx_ + i];
  if (d < 0.0f) {
    const Vec3 centre = origin_ + cell_ * Vec3(i + 0.5, j + 0.5, k + 0.5);
    const double exact = std::min(world_.signedDistanceUpTo(centre, reach_), reach_);
    // Stored rounded down (a float), so the bound stays a bound.
    d = std::max(0.0f, std::nextafter(static_cast<float>(exact), 0.0f));
  }
  return std::max(0.0, static_cast<double>(d) - half_diagonal_);
}

}  // namespace tensegrone::roadmap
