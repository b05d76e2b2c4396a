// The world's obstacle queries: a uniform xy grid of bounding boxes (spatial_index.hpp) searched
// ring by ring, best first by box lower bounds, and sphere tracing for segments.
#include "tensegrone/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tensegrone/world/world_impl.hpp"

namespace tensegrone::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Smallest sphere-tracing step (m): segmentClear is exact up to this much penetration of the
/// clearance.
constexpr double kMinStep = 1e-4;

Aabb indexExtent(const WorldSpec& spec, const std::vector<Aabb>& boxes) {
  Aabb e = spec.bounds;
  for (const Aabb& b : boxes) {
    e.min = e.min.cwiseMin(b.min);
    e.max = e.max.cwiseMax(b.max);
  }
  return e;
}

}  // namespace

std::vector<int> detail::WorldState::inRectangle(const Vec2& lo, const Vec2& hi) const {
  std::vector<int> out;
  const detail::CellRange r = index.rangeOf(lo, hi);
  for (int j = r.j0; j <= r.j1; ++j) {
    for (int i = r.i0; i <= r.i1; ++i) {
      for (const int* it = index.begin(i, j); it != index.end(i, j); ++it) {
        if (!index.isCanonical(*it, i, j, r.i0, r.j0)) continue;
        const Aabb& b = index.box(*it);
        if ((b.min.head<2>().array() <= hi.array()).all() &&
            (b.max.head<2>().array() >= lo.array()).all()) {
          out.push_back(*it);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

int detail::WorldState::slotOf(SurfaceId id) const {
  if (id < 0 || id >= static_cast<int>(component.size()) || component[id] == kAir) return -1;
  return slot[component[id]];
}

World::World(WorldSpec spec) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.spec = std::move(spec);
  std::vector<Aabb> boxes;
  for (const Obstacle& o : w.spec.obstacles) {
    boxes.push_back(boundingBox(o));
    w.rotation.push_back(detail::Rotation2::of(o));
  }
  w.index = detail::SpatialIndex(boxes, indexExtent(w.spec, boxes));
  detail::labelSurfaces(w);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const WorldSpec& World::spec() const { return impl_->spec; }
const Aabb& World::bounds() const { return impl_->spec.bounds; }

namespace {

/// Best-first nearest obstacle: rings of grid cells around p's cell, nearest first, each obstacle
/// met once; an obstacle is evaluated exactly only when its box's lower bound beats the best so
/// far, and the search stops when no cell beyond the ring can. Returns `best` unchanged when
/// nothing beats it.
double nearestObstacle(const detail::WorldState& w, const Vec3& p, double best, SurfaceId ignore,
                       int* nearest) {
  const int skip = w.slotOf(ignore);
  int best_k = -1;
  if (!w.index.empty()) {
    const Eigen::Vector2i c = w.index.cellOf(p.head<2>());
    auto visit = [&](int i, int j) {
      if (i < 0 || j < 0 || i >= w.index.nx() || j >= w.index.ny()) return;
      for (const int* it = w.index.begin(i, j); it != w.index.end(i, j); ++it) {
        const int k = *it;
        if (!w.index.isCanonical(k, i, j, c.x(), c.y())) continue;
        if (skip >= 0 && w.slotOf(k) == skip) continue;
        if (detail::distanceToBox(w.index.box(k), p) >= best) continue;
        const double d = detail::signedDistance(w.spec.obstacles[k], w.rotation[k], p).distance;
        if (d < best) {
          best = d;
          best_k = k;
        }
      }
    };
    for (int r = 0;; ++r) {
      const int i0 = c.x() - r, i1 = c.x() + r, j0 = c.y() - r, j1 = c.y() + r;
      const int ia = std::max(i0, 0), ib = std::min(i1, w.index.nx() - 1);
      for (int i = ia; i <= ib; ++i) visit(i, j0);
      if (r > 0) {
        for (int i = ia; i <= ib; ++i) visit(i, j1);
        for (int j = std::max(j0 + 1, 0); j <= std::min(j1 - 1, w.index.ny() - 1); ++j) {
          visit(i0, j);
          visit(i1, j);
        }
      }
      if (w.index.ringLowerBound(p.head<2>(), c.x(), c.y(), r) >= best) break;
    }
  }
  if (nearest) *nearest = best_k;
  return best;
}

}  // namespace

double World::signedDistance(const Vec3& p, SurfaceId ignore, int* nearest) const {
  return nearestObstacle(*impl_, p, kInf, ignore, nearest);
}

double World::signedDistanceUpTo(const Vec3& p, double max_dist, SurfaceId ignore) const {
  return nearestObstacle(*impl_, p, max_dist, ignore, nullptr);
}

bool World::segmentClear(const Vec3& a, const Vec3& b, double clearance, SurfaceId ignore) const {
  const double length = (b - a).norm();
  const Vec3 dir = length > 0.0 ? Vec3((b - a) / length) : Vec3::Zero();
  // Sphere tracing with the exact distance: a ball of radius d - clearance around a clear point is
  // clear, so the next sample is that far along the segment (at least kMinStep).
  double t = 0.0;
  for (;;) {
    const Vec3 p = a + t * dir;
    const double d = signedDistanceUpTo(p, clearance + (length - t), ignore);
    if (d < clearance) return false;
    if (d >= clearance + (length - t) || t >= length) return true;
    t = std::min(length, t + std::max(d - clearance, kMinStep));
  }
}

std::vector<int> World::obstaclesInBox(const Aabb& box) const {
  std::vector<int> out = impl_->inRectangle(box.min.head<2>(), box.max.head<2>());
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](int k) {
                             const Aabb& b = impl_->index.box(k);
                             return b.min.z() > box.max.z() || b.max.z() < box.min.z();
                           }),
            out.end());
  return out;
}

}  // namespace tensegrone::world
