// Rollable surfaces: the ground and the components of rollable tops (union-find over tops at one
// height whose footprints touch or overlap, labeled by the smallest obstacle index; scenario.md).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "tensegrone/world/detail/union_boundary.hpp"
#include "tensegrone/world/detail/world_impl.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::world {
namespace {

/// Tops within this height difference are one surface (scenario.md).
constexpr double kHeightTol = 1e-6;
/// Footprints closer than this touch (far below the 1 mm a real gap has).
constexpr double kTouchTol = 1e-6;
/// Rows of the union-area integration over a surface's y extent (see unionArea).
constexpr double kAreaRows = 2048.0;

using Interval = std::pair<double, double>;

bool rollableTop(const Obstacle& o) { return o.type != ShapeType::kSphere && o.top_rollable; }

int findRoot(std::vector<int>& parent, int k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

/// Sum of the lengths of a union of intervals clipped to [lo, hi].
double unionLength(std::vector<Interval>& iv, double lo, double hi) {
  std::sort(iv.begin(), iv.end());
  double total = 0.0, end = lo;
  for (const Interval& i : iv) {
    const double a = std::max(i.first, end), b = std::min(i.second, hi);
    if (b > a) total += b - a;
    end = std::max(end, std::min(i.second, hi));
  }
  return total;
}

/// Area of the union of footprints clipped to [lo, hi], by exact row intervals integrated in y with
/// the midpoint rule over slabs split at every vertex height (exact for axis-aligned boxes; for
/// yawed polygons exact except in slabs where two edges cross; circles: relative error ~1e-5).
/// Rows at most `dy` apart (0: kAreaRows rows over [lo, hi]).
double unionArea(const std::vector<const Obstacle*>& fps, const Vec2& lo, const Vec2& hi,
                 double dy = 0.0) {
  if (fps.empty() || hi.x() <= lo.x() || hi.y() <= lo.y()) return 0.0;
  std::vector<double> ys{lo.y(), hi.y()};
  std::vector<Interval> yr;
  for (const Obstacle* o : fps) {
    yr.push_back(detail::footprintYRange(*o));
    if (o->type == ShapeType::kCylinder) {
      ys.insert(ys.end(), {yr.back().first, yr.back().second});
    } else {
      const std::vector<Vec2> poly =
          o->type == ShapeType::kBox ? detail::boxCorners(*o) : o->polygon;
      for (const Vec2& v : poly) ys.push_back(v.y());
    }
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  if (!(dy > 0.0)) dy = (hi.y() - lo.y()) / kAreaRows;
  double area = 0.0;
  std::vector<Interval> iv;
  for (std::size_t s = 0; s + 1 < ys.size(); ++s) {
    const double ya = std::max(ys[s], lo.y()), yb = std::min(ys[s + 1], hi.y());
    if (yb <= ya) continue;
    const int n = std::max(1, static_cast<int>(std::ceil((yb - ya) / dy)));
    const double h = (yb - ya) / n;
    for (int r = 0; r < n; ++r) {
      const double y = ya + (r + 0.5) * h;
      iv.clear();
      for (std::size_t k = 0; k < fps.size(); ++k) {
        if (y > yr[k].first && y < yr[k].second) detail::footprintRow(*fps[k], y, iv);
      }
      area += h * unionLength(iv, lo.x(), hi.x());
    }
  }
  return area;
}

/// Unites rollable tops at one height whose footprints touch or overlap; the root is the smallest
/// index.
std::vector<int> labelComponents(const detail::WorldState& w) {
  const std::vector<Obstacle>& obs = w.spec.obstacles;
  std::vector<int> parent(obs.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int k = 0; k < static_cast<int>(obs.size()); ++k) {
    if (!rollableTop(obs[k])) continue;
    const Aabb& b = w.index.box(k);
    const Vec2 lo = b.min.head<2>().array() - kTouchTol, hi = b.max.head<2>().array() + kTouchTol;
    for (int j : w.inRectangle(lo, hi)) {
      if (j <= k || !rollableTop(obs[j])) continue;
      if (std::abs(topHeight(obs[j]) - topHeight(obs[k])) > kHeightTol) continue;
      if (detail::footprintGap(obs[k], obs[j]) > kTouchTol) continue;
      const int a = findRoot(parent, k), c = findRoot(parent, j);
      parent[std::max(a, c)] = std::min(a, c);
    }
  }
  for (int k = 0; k < static_cast<int>(obs.size()); ++k) parent[k] = findRoot(parent, k);
  return parent;
}

Surface groundSurface(const detail::WorldState& w) {
  Surface g;
  g.id = kGround;
  const Aabb& bounds = w.spec.bounds;
  g.height = bounds.min.z();
  g.box = bounds;
  g.box.max.z() = g.height;
  // Footprints standing on the ground that touch or overlap form clusters (union-find over the
  // index); the union's area is the sum of the clusters' unions, a lone footprint inside the bounds
  // being its exact area. Rows then meet only their cluster's footprints, not every footprint: the
  // cost follows the clusters' sizes (about N log N for a city, docs/benchmarks.md "Kilometre
  // worlds"), where one integration over the bounds grew as N times the vertex count.
  const std::vector<Obstacle>& obs = w.spec.obstacles;
  const int n = static_cast<int>(obs.size());
  const auto takes = [&](int k) { return w.on_ground[k] && obs[k].type != ShapeType::kSphere; };
  std::vector<int> parent(obs.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int k = 0; k < n; ++k) {
    if (!takes(k)) continue;
    const Aabb& b = w.index.box(k);
    const Vec2 blo = b.min.head<2>().array() - kTouchTol, bhi = b.max.head<2>().array() + kTouchTol;
    for (int j : w.inRectangle(blo, bhi)) {
      if (j <= k || !takes(j) || detail::footprintGap(obs[k], obs[j]) > kTouchTol) continue;
      const int a = findRoot(parent, k), c = findRoot(parent, j);
      parent[std::max(a, c)] = std::min(a, c);
    }
  }
  std::vector<std::vector<int>> members(obs.size());
  for (int k = 0; k < n; ++k)
    if (takes(k)) members[findRoot(parent, k)].push_back(k);
  const Vec2 lo = bounds.min.head<2>(), hi = bounds.max.head<2>();
  double taken = 0.0;
  for (int r = 0; r < n; ++r) {
    if (members[r].empty()) continue;
    Aabb box = w.index.box(members[r][0]);
    std::vector<const Obstacle*> fps;
    for (int k : members[r]) {
      fps.push_back(&obs[k]);
      box.min = box.min.cwiseMin(w.index.box(k).min);
      box.max = box.max.cwiseMax(w.index.box(k).max);
    }
    const Vec2 clo = box.min.head<2>().cwiseMax(lo), chi = box.max.head<2>().cwiseMin(hi);
    const bool inside = clo == box.min.head<2>() && chi == box.max.head<2>();
    // Rows as far apart as one integration over the bounds would put them.
    taken += fps.size() == 1 && inside ? footprintArea(*fps[0])
                                       : unionArea(fps, clo, chi, (hi.y() - lo.y()) / kAreaRows);
  }
  g.area = (hi - lo).prod() - taken;
  return g;
}

/// `members`: the component's rollable tops, ascending (root first).
Surface topSurface(const detail::WorldState& w, int root, const std::vector<int>& members) {
  Surface s;
  s.id = root;
  s.height = topHeight(w.spec.obstacles[root]);
  std::vector<const Obstacle*> fps;
  s.box = w.index.box(root);
  for (int k : members) {
    s.obstacles.push_back(k);
    fps.push_back(&w.spec.obstacles[k]);
    s.box.min = s.box.min.cwiseMin(w.index.box(k).min);
    s.box.max = s.box.max.cwiseMax(w.index.box(k).max);
  }
  s.box.min.z() = s.box.max.z() = s.height;
  s.area = fps.size() == 1 ? footprintArea(*fps[0])
                           : unionArea(fps, s.box.min.head<2>(), s.box.max.head<2>());
  return s;
}

}  // namespace

namespace detail {

void labelSurfaces(WorldState& w) {
  const std::vector<Obstacle>& obs = w.spec.obstacles;
  const double ground = w.spec.bounds.min.z();
  w.on_ground.assign(obs.size(), 0);
  for (std::size_t k = 0; k < obs.size(); ++k) {
    w.on_ground[k] = std::abs(zBottom(obs[k]) - ground) <= kHeightTol;
  }
  const std::vector<int> roots = labelComponents(w);
  w.component.assign(obs.size(), kAir);
  w.slot.assign(obs.size(), -1);
  if (w.spec.ground_rollable) w.surfaces.push_back(groundSurface(w));
  // Members grouped by root in one pass (one scan per component would be N x components).
  std::vector<std::vector<int>> members(obs.size());
  for (int k = 0; k < static_cast<int>(obs.size()); ++k)
    if (rollableTop(obs[k])) members[roots[k]].push_back(k);
  for (int k = 0; k < static_cast<int>(obs.size()); ++k) {
    if (!rollableTop(obs[k])) continue;
    w.component[k] = roots[k];
    if (roots[k] != k) continue;
    w.slot[k] = static_cast<int>(w.surfaces.size());
    w.surfaces.push_back(topSurface(w, k, members[k]));
  }
}

}  // namespace detail

const std::vector<Surface>& World::surfaces() const { return impl_->surfaces; }

const Surface* World::surface(SurfaceId id) const {
  if (id == kGround) return impl_->spec.ground_rollable ? &impl_->surfaces.front() : nullptr;
  if (impl_->mapTopOf(id) >= 0) return &impl_->surfaces[impl_->map_slot[id - kMapSurfaceBase]];
  const int s = impl_->slotOf(id);
  return s < 0 ? nullptr : &impl_->surfaces[s];
}

double World::surfaceHeight(SurfaceId id) const {
  const Surface* s = id == kGround ? nullptr : surface(id);
  return s ? s->height : groundHeight();
}

SurfaceId World::surfaceOfObstacle(int k) const {
  if (k < 0 || k >= static_cast<int>(impl_->component.size())) return kAir;
  return impl_->component[k];
}

namespace {

/// Signed footprint distance of obstacle k at xy.
double footprintAt(const detail::WorldState& w, int k, const Vec2& xy) {
  return detail::footprintDistance(w.spec.obstacles[k], w.rotation[k], xy).distance;
}

/// Ground support: inside the bounds by `margin`, and at least `margin` from every footprint of an
/// obstacle standing on the ground (margin 0: not strictly inside one).
bool onGround(const detail::WorldState& w, const Vec2& xy, double margin) {
  if (!w.spec.ground_rollable) return false;
  const Aabb& b = w.spec.bounds;
  if ((xy.array() - margin < b.min.head<2>().array()).any() ||
      (xy.array() + margin > b.max.head<2>().array()).any()) {
    return false;
  }
  for (int k : w.inRectangle(xy.array() - margin, xy.array() + margin)) {
    if (!w.on_ground[k] || w.spec.obstacles[k].type == ShapeType::kSphere) continue;
    const double d = footprintAt(w, k, xy);
    if (margin > 0.0 ? d < margin : d < 0.0) return false;
  }
  return true;
}

/// Largest depth of xy inside one footprint of the component (negative: outside all).
double depthInComponent(const detail::WorldState& w, int root, const Vec2& xy) {
  double depth = -std::numeric_limits<double>::infinity();
  for (int k : w.inRectangle(xy, xy)) {
    if (w.component[k] == root) depth = std::max(depth, -footprintAt(w, k, xy));
  }
  return depth;
}

}  // namespace

bool World::onSurface(SurfaceId id, const Vec2& xy) const {
  const Impl& w = *impl_;
  if (id == kGround)
    return onGround(w, xy, 0.0) && (!w.map || (w.map_ground >= 0 && w.mapColumnAt(xy) >= 0 &&
                                               w.mapSurfaceOn(w.map_ground, w.mapColumnAt(xy))));
  if (const int t = w.mapTopOf(id); t >= 0)
    return w.mapColumnAt(xy) >= 0 && w.mapSurfaceOn(t, w.mapColumnAt(xy));
  const int s = impl_->slotOf(id);
  return s >= 0 && depthInComponent(*impl_, impl_->surfaces[s].id, xy) >= 0.0;
}

bool World::diskOnSurface(SurfaceId id, const Vec2& xy, double r) const {
  const Impl& w = *impl_;
  if (id == kGround)
    return onGround(w, xy, r) &&
           (!w.map || (w.map_ground >= 0 && w.diskOnMapSurface(w.map_ground, xy, r)));
  if (const int t = w.mapTopOf(id); t >= 0) return w.diskOnMapSurface(t, xy, r);
  const int s = impl_->slotOf(id);
  if (s < 0) return false;
  const int root = impl_->surfaces[s].id;
  const double depth = depthInComponent(*impl_, root, xy);
  if (depth >= r) return true;  // wholly inside one top
  if (depth < 0.0 || impl_->surfaces[s].obstacles.size() == 1) return false;
  // Spanning several tops: on the union iff no piece of the union's boundary comes nearer than r.
  std::vector<const Obstacle*> near;
  for (int k : impl_->inRectangle(xy.array() - r - kTouchTol, xy.array() + r + kTouchTol)) {
    if (impl_->component[k] == root) near.push_back(&impl_->spec.obstacles[k]);
  }
  return detail::distanceToUnionBoundary(near, xy) >= r;
}

SurfaceId World::surfaceAt(const Vec3& p, double tol) const {
  const Impl& w = *impl_;
  SurfaceId best = kAir;
  for (int k : w.inRectangle(p.head<2>(), p.head<2>())) {
    if (w.component[k] == kAir || std::abs(topHeight(w.spec.obstacles[k]) - p.z()) > tol) continue;
    if (footprintAt(w, k, p.head<2>()) <= 0.0)
      best = best == kAir ? w.component[k] : std::min(best, w.component[k]);
  }
  if (best != kAir) return best;
  if (w.map) {
    const long col = w.mapColumnAt(p.head<2>());
    const int s = col >= 0 ? w.map_column[col] : -1;
    if (s >= 0 && std::abs(w.map_surfaces[s].height - p.z()) <= tol)
      return kMapSurfaceBase + w.map_surfaces[s].id;
  }
  if (std::abs(p.z() - w.spec.bounds.min.z()) <= tol && onSurface(kGround, p.head<2>()))
    return kGround;
  return kAir;
}

}  // namespace tensegrone::world
