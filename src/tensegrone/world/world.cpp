// The world's obstacle queries: a uniform xy grid of bounding boxes (spatial_index.hpp) searched
// ring by ring, best first by box lower bounds, and exact segment tests (segment.hpp).
#include "tensegrone/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tensegrone/world/detail/segment.hpp"
#include "tensegrone/world/detail/world_impl.hpp"

namespace tensegrone::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
      for (const detail::CellEntry* e = index.begin(i, j); e != index.end(i, j); ++e) {
        if (!e->canonical(i, j, r.i0, r.j0)) continue;
        if ((e->box.min.head<2>().array() <= hi.array()).all() &&
            (e->box.max.head<2>().array() >= lo.array()).all()) {
          out.push_back(e->k);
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
    w.prepared.emplace_back(o);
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

/// Candidates met so far, by box lower bound: a small inline buffer (queries meet few obstacles).
class Candidates {
 public:
  void push(double lb, int k) {
    if (size_ < kInline) {
      inline_[size_++] = {lb, k};
    } else {
      overflow_.push_back({lb, k});
    }
  }
  bool empty() const { return size_ == 0 && overflow_.empty(); }
  /// Removes and returns the candidate of smallest lower bound (ties: smallest index).
  std::pair<double, int> popMin() {
    std::pair<double, int>* best = nullptr;
    for (int i = 0; i < size_; ++i)
      if (!best || inline_[i] < *best) best = &inline_[i];
    for (auto& c : overflow_)
      if (!best || c < *best) best = &c;
    const std::pair<double, int> out = *best;
    *best = overflow_.empty() ? inline_[--size_] : overflow_.back();
    if (!overflow_.empty()) overflow_.pop_back();
    return out;
  }
  double minBound() const {
    double m = kInf;
    for (int i = 0; i < size_; ++i) m = std::min(m, inline_[i].first);
    for (const auto& c : overflow_) m = std::min(m, c.first);
    return m;
  }

 private:
  static constexpr int kInline = 32;
  std::pair<double, int> inline_[kInline];
  int size_ = 0;
  std::vector<std::pair<double, int>> overflow_;
};

/// Best-first nearest obstacle: rings of grid cells around p's cell, nearest first, each obstacle
/// met once; obstacles are evaluated exactly in the order of their box lower bounds, only while
/// that bound beats the best so far and no unvisited cell could hold a nearer box. Returns `best`
/// unchanged when nothing beats it.
double nearestObstacle(const detail::WorldState& w, const Vec3& p, double best, SurfaceId ignore,
                       int* nearest) {
  const int skip = w.slotOf(ignore);
  int best_k = -1;
  if (!w.index.empty()) {
    const Eigen::Vector2i c = w.index.cellOf(p.head<2>());
    Candidates cand;
    auto visit = [&](int i, int j) {
      for (const detail::CellEntry* e = w.index.begin(i, j); e != w.index.end(i, j); ++e) {
        if (!e->canonical(i, j, c.x(), c.y())) continue;
        if (skip >= 0 && w.slotOf(e->k) == skip) continue;
        const double lb = detail::distanceToBox(e->box, p);
        if (lb < best) cand.push(lb, e->k);
      }
    };
    for (int r = 0;; ++r) {
      const int i0 = c.x() - r, i1 = c.x() + r, j0 = c.y() - r, j1 = c.y() + r;
      const int ia = std::max(i0, 0), ib = std::min(i1, w.index.nx() - 1);
      if (j0 >= 0)
        for (int i = ia; i <= ib; ++i) visit(i, j0);
      if (r > 0) {
        if (j1 < w.index.ny())
          for (int i = ia; i <= ib; ++i) visit(i, j1);
        for (int j = std::max(j0 + 1, 0); j <= std::min(j1 - 1, w.index.ny() - 1); ++j) {
          if (i0 >= 0) visit(i0, j);
          if (i1 < w.index.nx()) visit(i1, j);
        }
      }
      const double ring = w.index.ringLowerBound(p.head<2>(), c.x(), c.y(), r);
      while (!cand.empty() && cand.minBound() < std::min(ring, best)) {
        const auto [lb, k] = cand.popMin();
        if (lb >= best) continue;
        const double d = w.prepared[k].distance(p);
        if (d < best || (d == best && k < best_k)) {
          best = d;
          best_k = k;
        }
      }
      if (ring >= best) break;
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

// Candidates from the spatial index (the segment's xy box grown by the clearance), a slab test
// against each one's bounding box grown by the clearance, then the exact test of segment.hpp.
bool World::segmentClear(const Vec3& a, const Vec3& b, double clearance, SurfaceId ignore) const {
  const detail::WorldState& w = *impl_;
  const int skip = w.slotOf(ignore);
  const Vec2 lo = a.head<2>().cwiseMin(b.head<2>()).array() - clearance;
  const Vec2 hi = a.head<2>().cwiseMax(b.head<2>()).array() + clearance;
  const double z_lo = std::min(a.z(), b.z()) - clearance, z_hi = std::max(a.z(), b.z()) + clearance;
  const detail::CellRange r = w.index.rangeOf(lo, hi);
  for (int j = r.j0; j <= r.j1; ++j) {
    for (int i = r.i0; i <= r.i1; ++i) {
      for (const detail::CellEntry* e = w.index.begin(i, j); e != w.index.end(i, j); ++e) {
        const Aabb& box = e->box;
        if (box.min.z() > z_hi || box.max.z() < z_lo || box.min.x() > hi.x() ||
            box.max.x() < lo.x() || box.min.y() > hi.y() || box.max.y() < lo.y()) {
          continue;
        }
        if (!e->canonical(i, j, r.i0, r.j0)) continue;
        if (detail::segmentMissesBox(a, b, box.min, box.max, clearance)) continue;
        if (skip >= 0 && w.slotOf(e->k) == skip) continue;
        if (!detail::segmentClearOf(w.prepared[e->k], a, b, clearance)) return false;
      }
    }
  }
  return true;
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

void World::nearby(const Aabb& box, SurfaceId ignore, Nearby* out) const {
  const detail::WorldState& w = *impl_;
  const int skip = w.slotOf(ignore);
  out->shapes_.clear();
  out->index_.clear();
  for (int k : obstaclesInBox(box)) {
    if (skip >= 0 && w.slotOf(k) == skip) continue;
    out->shapes_.push_back(&w.prepared[k]);
    out->index_.push_back(k);
  }
}

double World::topIn(const Aabb& box) const {
  double top = -kInf;
  for (int k : obstaclesInBox(box)) top = std::max(top, impl_->index.box(k).max.z());
  return top;
}

std::vector<Footprint> World::standingFootprints(double min_top) const {
  std::vector<Footprint> out;
  for (const Obstacle& o : impl_->spec.obstacles) {
    const Aabb b = boundingBox(o);
    if (b.min.z() <= groundHeight() + 1e-9 && b.max.z() >= groundHeight() + min_top &&
        o.type != ShapeType::kSphere)
      out.push_back({o, b});
  }
  return out;
}

}  // namespace tensegrone::world
