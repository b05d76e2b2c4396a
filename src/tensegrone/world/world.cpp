// The world's obstacle queries: a uniform xy grid of bounding boxes (spatial_index.hpp) searched
// ring by ring, best first by box lower bounds, and exact segment tests (segment.hpp).
#include "tensegrone/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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

int detail::WorldState::mapTopOf(SurfaceId id) const {
  if (!map || id < kMapSurfaceBase || id - kMapSurfaceBase >= static_cast<int>(map_top.size()))
    return -1;
  return map_top[id - kMapSurfaceBase];
}

int detail::WorldState::mapFloor(SurfaceId ignore) const {
  const int t = mapTopOf(ignore);
  if (t < 0) return 0;
  return map->cellOf(Vec3(map->origin().x(), map->origin().y(), map_surfaces[t].height)).z() + 1;
}

long detail::WorldState::mapColumnAt(const Vec2& xy) const {
  const Eigen::Vector3i c = map->cellOf(Vec3(xy.x(), xy.y(), map->origin().z()));
  if (c.x() < 0 || c.y() < 0 || c.x() >= map->dims().x() || c.y() >= map->dims().y()) return -1;
  return c.x() + static_cast<long>(map->dims().x()) * c.y();
}

bool detail::WorldState::diskOnMapSurface(int s, const Vec2& xy, double r) const {
  const double res = map->resolution();
  const Vec2 o = map->origin().head<2>();
  const int i0 = static_cast<int>(std::floor((xy.x() - r - o.x()) / res));
  const int i1 = static_cast<int>(std::floor((xy.x() + r - o.x()) / res));
  const int j0 = static_cast<int>(std::floor((xy.y() - r - o.y()) / res));
  const int j1 = static_cast<int>(std::floor((xy.y() + r - o.y()) / res));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const Vec2 lo = o + res * Vec2(i, j), hi = lo + Vec2::Constant(res);
      const Vec2 q = xy.cwiseMax(lo).cwiseMin(hi);
      if ((q - xy).norm() >= r) continue;  // the disk only touches this column
      if (i < 0 || j < 0 || i >= map->dims().x() || j >= map->dims().y()) return false;
      if (!mapSurfaceOn(s, i + static_cast<long>(map->dims().x()) * j)) return false;
    }
  return true;
}

namespace {

MapSettings mapSettingsOf(const MapSpec& m) {
  MapSettings s;
  s.resolution_m = m.resolution_m;
  s.occupied_threshold = m.occupied_threshold;
  s.free_threshold = m.free_threshold;
  s.unknown_is_free = m.unknown_free;
  s.sensor_origins = m.sensor_origins;
  s.max_range_m = m.max_range_m > 0.0 ? m.max_range_m : -1.0;
  s.sensor_step_deg = m.sensor_step_deg;
  s.no_return_free = m.no_return_free;
  s.min_elevation_deg = m.min_elevation_deg;
  s.max_elevation_deg = m.max_elevation_deg;
  return s;
}

/// Closes the map ground's holes up to 2 kGroundHole columns wide (a dilation, then an
/// erosion): a sparse scan leaves ground columns without a return far from its viewpoints, and a
/// resting disk must lie wholly on ground (docs/maps.md). A column under an obstacle or a top never
/// becomes ground.
constexpr int kGroundHole = 2;

void closeGroundHoles(detail::WorldState& w) {
  if (w.map_ground < 0) return;
  const OccupancyMap& m = *w.map;
  const int nx = m.dims().x(), ny = m.dims().y();
  const auto at = [nx](int i, int j) { return i + static_cast<std::size_t>(nx) * j; };
  const auto window = [&](const std::vector<char>& in, int i, int j, bool all) {
    for (int b = j - kGroundHole; b <= j + kGroundHole; ++b)
      for (int a = i - kGroundHole; a <= i + kGroundHole; ++a) {
        const bool v = a < 0 || b < 0 || a >= nx || b >= ny ? all : in[at(a, b)] != 0;
        if (v != all) return !all;
      }
    return all;
  };
  std::vector<char> grown(static_cast<std::size_t>(nx) * ny, 0), closed(grown.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) grown[at(i, j)] = window(w.map_ground_column, i, j, false);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) closed[at(i, j)] = window(grown, i, j, true);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (closed[at(i, j)] && w.map_column[at(i, j)] < 0 && !m.blocked(i, j, 1))
        w.map_ground_column[at(i, j)] = 1;
}

/// Caps every top's columns at the height its points give (docs/maps.md, The world from a map):
/// its cells' upper faces lie up to a cell above it, so a body resting at that height, or a
/// flight's descent onto it, would otherwise meet the top's own cells. The capped cell is the top's
/// cell (blocked, under a cell that is not), in the layer holding the height or the one above (a
/// top near a cell boundary spreads its points over both). Tops without points (octrees: heights
/// at the cells' centres) keep their cells whole.
void capTops(const detail::WorldState& w, OccupancyMap& m) {
  const int nx = m.dims().x();
  for (const MapSurface& s : w.map_surfaces) {
    if (s.id == kGround || s.points == 0) continue;
    const int kz = m.cellOf(Vec3(m.origin().x(), m.origin().y(), s.height)).z();
    for (int c : s.cells) {
      const int i = c % nx, j = c / nx;
      for (int kt : {kz + 1, kz})
        if (m.blocked(i, j, kt) && !m.blocked(i, j, kt + 1)) {
          m.capColumn(i, j, kt, s.height);
          break;
        }
    }
  }
}

/// The occupancy of world.map and the surfaces found in it, labeled (docs/maps.md).
void addMap(detail::WorldState& w) {
  const MapSpec& spec = *w.spec.map;
  const auto map = std::make_shared<OccupancyMap>(
      OccupancyMap::fromData(*spec.data, w.spec.bounds, mapSettingsOf(spec)));
  w.map = map;
  w.map_surfaces =
      findSurfaces(*w.map, MapSurfaceSettings{spec.step_m, spec.max_slope_deg, spec.min_radius_m});
  const Eigen::Vector3i dims = w.map->dims();
  w.map_column.assign(static_cast<std::size_t>(dims.x()) * dims.y(), -1);
  w.map_ground_column.assign(w.map_column.size(), 0);
  for (int s = 0; s < static_cast<int>(w.map_surfaces.size()); ++s) {
    const MapSurface& m = w.map_surfaces[s];
    if (m.id == kGround) {
      w.map_ground = s;
      for (int c : m.cells) w.map_ground_column[c] = 1;
      continue;
    }
    for (int c : m.cells) w.map_column[c] = s;
    if (m.id >= static_cast<int>(w.map_top.size())) {
      w.map_top.resize(m.id + 1, -1);
      w.map_slot.resize(m.id + 1, -1);
    }
    w.map_top[m.id] = s;
    w.map_slot[m.id] = static_cast<int>(w.surfaces.size());
    Surface top;
    top.id = kMapSurfaceBase + m.id;
    top.height = m.height;
    top.area = m.area;
    top.box = m.box;
    w.surfaces.push_back(top);
  }
  closeGroundHoles(w);
  capTops(w, *map);
}

}  // namespace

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
  if (w.spec.map && w.spec.map->data) addMap(w);
}

const OccupancyMap* World::map() const { return impl_->map.get(); }
const std::vector<MapSurface>& World::mapSurfaces() const { return impl_->map_surfaces; }

std::string Nearby::name(std::size_t i) const {
  if (index_[i] >= 0) return "obstacle " + std::to_string(index_[i]);
  const Vec3& c = shapes_[i]->obstacle().center;
  std::ostringstream s;
  s << "an occupied map cell near (" << c.x() << ", " << c.y() << ", " << c.z() << ")";
  return s.str();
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
  double d = nearestObstacle(*impl_, p, kInf, ignore, nearest);
  if (impl_->map) {
    const double m = impl_->map->signedDistance(p, d, impl_->mapFloor(ignore));
    if (m < d) {
      d = m;
      if (nearest) *nearest = -1;  // a map cell: no obstacle index
    }
  }
  return d;
}

double World::signedDistanceUpTo(const Vec3& p, double max_dist, SurfaceId ignore) const {
  const double d = nearestObstacle(*impl_, p, max_dist, ignore, nullptr);
  if (!impl_->map) return d;
  return std::min(d, impl_->map->signedDistance(p, std::min(d, max_dist), impl_->mapFloor(ignore)));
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
  return !w.map || w.map->segmentClear(a, b, clearance, w.mapFloor(ignore));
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
  out->owned_.clear();
  if (!w.map) return;
  // The map's blocked cells in the box merged into boxes (the same union, fewer boxes): runs along
  // x, runs of equal runs along y, then of equal rectangles along z (docs/maps.md, Queries).
  const OccupancyMap& m = *w.map;
  const Eigen::Vector3i lo = m.cellOf(box.min).cwiseMax(Eigen::Vector3i(0, 0, w.mapFloor(ignore)));
  const Eigen::Vector3i hi = m.cellOf(box.max).cwiseMin(m.dims() - Eigen::Vector3i::Ones());
  struct Rect {
    int i0, i1, j0, j1;  // cells [i0, i1] x [j0, j1]
    double z0, z1;       // its z extent (a top's cell capped)
    bool operator==(const Rect& o) const {
      return i0 == o.i0 && i1 == o.i1 && j0 == o.j0 && j1 == o.j1;
    }
  };
  std::vector<Rect> below, open, layer, rows;  // boxes growing along z; this layer's rectangles
  const auto emit = [&](const Rect& r) {
    const Aabb a = m.cellBox(r.i0, r.j0, 0), b = m.cellBox(r.i1, r.j1, 0);
    Obstacle o;
    o.type = ShapeType::kBox;
    o.center =
        Vec3(0.5 * (a.min.x() + b.max.x()), 0.5 * (a.min.y() + b.max.y()), 0.5 * (r.z0 + r.z1));
    o.size = Vec3(b.max.x() - a.min.x(), b.max.y() - a.min.y(), r.z1 - r.z0);
    out->owned_.emplace_back(o);
  };
  for (int k = lo.z(); k <= hi.z(); ++k) {
    layer.clear();
    rows.clear();  // rectangles still growing along y: those that ended at row j - 1
    for (int j = lo.y(); j <= hi.y(); ++j) {
      std::vector<Rect> next;
      for (int i = lo.x(); i <= hi.x(); ++i) {
        if (!m.blocked(i, j, k)) continue;
        const Aabb a = m.blockedBox(i, j, k);
        int end = i;
        while (end + 1 <= hi.x() && m.blocked(end + 1, j, k) &&
               m.blockedBox(end + 1, j, k).max.z() == a.max.z())
          ++end;
        Rect r{i, end, j, j, a.min.z(), a.max.z()};
        for (Rect& g : rows)
          if (g.i0 == r.i0 && g.i1 == r.i1 && g.z1 == r.z1 && g.j1 == j - 1) {
            r.j0 = g.j0;
            g.j1 = -2;  // taken
            break;
          }
        next.push_back(r);
        i = end;
      }
      for (const Rect& g : rows)
        if (g.j1 != -2) layer.push_back(g);
      rows.swap(next);
    }
    layer.insert(layer.end(), rows.begin(), rows.end());
    // Along z: a rectangle equal to one of the layer below whose box ends where this layer begins.
    open.clear();
    for (Rect r : layer) {
      for (Rect& g : below)
        if (g == r && g.z1 == r.z0) {
          r.z0 = g.z0;
          g.j1 = -2;
          break;
        }
      open.push_back(r);
    }
    for (const Rect& g : below)
      if (g.j1 != -2) emit(g);
    below.swap(open);
  }
  for (const Rect& g : below) emit(g);
  for (const PreparedObstacle& o : out->owned_) {
    out->shapes_.push_back(&o);
    out->index_.push_back(-1);
  }
}

double World::topIn(const Aabb& box) const {
  double top = -kInf;
  for (int k : obstaclesInBox(box)) top = std::max(top, impl_->index.box(k).max.z());
  if (!impl_->map) return top;
  const OccupancyMap& m = *impl_->map;
  const Eigen::Vector3i lo = m.cellOf(box.min).cwiseMax(0);
  const Eigen::Vector3i hi = m.cellOf(box.max).cwiseMin(m.dims() - Eigen::Vector3i::Ones());
  for (int j = lo.y(); j <= hi.y(); ++j)
    for (int i = lo.x(); i <= hi.x(); ++i)
      for (int k = hi.z(); k >= lo.z(); --k)
        if (m.blocked(i, j, k)) {
          top = std::max(top, m.blockedBox(i, j, k).max.z());
          break;
        }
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
  if (!impl_->map) return out;
  // A map column stands when its blocked cells run up from the ground's layer to min_top; runs of
  // standing columns along x are one footprint.
  const OccupancyMap& m = *impl_->map;
  const Eigen::Vector3i d = m.dims();
  auto top = [&](int i, int j) {
    int k = 1;
    while (k < d.z() && m.blocked(i, j, k)) ++k;
    return k == 1 ? -kInf : m.blockedBox(i, j, k - 1).max.z();
  };
  for (int j = 0; j < d.y(); ++j)
    for (int i = 0; i < d.x(); ++i) {
      double t = top(i, j);
      if (t < groundHeight() + min_top) continue;
      int end = i;
      double run_top = t;
      while (end + 1 < d.x() && (t = top(end + 1, j)) >= groundHeight() + min_top) {
        ++end;
        run_top = std::max(run_top, t);
      }
      Obstacle run;
      run.type = ShapeType::kBox;
      const Aabb a = m.cellBox(i, j, 0), b = m.cellBox(end, j, 0);
      run.center = Vec3(0.5 * (a.min.x() + b.max.x()), 0.5 * (a.min.y() + b.max.y()),
                        0.5 * (groundHeight() + run_top));
      run.size = Vec3(b.max.x() - a.min.x(), b.max.y() - a.min.y(), run_top - groundHeight());
      out.push_back({run, boundingBox(run)});
      i = end;
    }
  return out;
}

}  // namespace tensegrone::world
