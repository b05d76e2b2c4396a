#include "tensegrone/roadmap/visibility.hpp"

#include <algorithm>
#include <cmath>

#include "tensegrone/roadmap/uvd.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::roadmap {
namespace {

constexpr double kSameHeight = 1e-9;
/// How far beyond the body radius a UVD margin looks (a longer look costs more per query).
constexpr double kMarginReach = 2.0;
/// The climb corridor's top lies this far above support + body radius + aerial clearance (m).
constexpr double kCorridorSlack = 1e-3;
/// Footprint checks along a roll segment try one enlarged disk over a run of check points only
/// while the run is at most this long (m): a larger disk meets too many footprints to pay off.
constexpr double kMaxDiskRun = 2.0;

double rises(const Polyline& polyline) {
  double rise = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    rise += std::max(0.0, polyline[i].z() - polyline[i - 1].z());
  }
  return rise;
}

}  // namespace

double polylineLength(const Polyline& polyline) {
  double length = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i)
    length += (polyline[i] - polyline[i - 1]).norm();
  return length;
}

// Sec. 3 edge costs from the robot's energy model (core/scenario.hpp EnergyModel).
double travelCost(LinkKind kind, const Polyline& polyline, const EnergyModel& energy) {
  const double length = polylineLength(polyline);
  if (kind == LinkKind::kRoll) return energy.roll_per_m * length;
  double cost = energy.fly_per_m * length + energy.climb_per_m * rises(polyline);
  if (kind == LinkKind::kTakeoff) cost += energy.takeoff;
  if (kind == LinkKind::kLanding) cost += energy.landing;
  return cost;
}

Link reversed(const Link& link) {
  Link r{link.kind, Polyline(link.polyline.rbegin(), link.polyline.rend())};
  if (link.kind == LinkKind::kTakeoff) r.kind = LinkKind::kLanding;
  if (link.kind == LinkKind::kLanding) r.kind = LinkKind::kTakeoff;
  return r;
}

ModeVisibility::ModeVisibility(const world::World& world, const RoadmapQuery& query)
    : world_(world), query_(query), grid_(world, kSurfaceGridMargin) {}

double ModeVisibility::restingZ(SurfaceId surface) const {
  const world::Surface* s = world_.surface(surface);
  const double height = s != nullptr ? s->height : world_.groundHeight();
  return height + query_.centre_height;
}

bool ModeVisibility::horizontallyInBounds(const Vec3& p) const {
  const Aabb& b = world_.bounds();
  const double r = query_.body_radius;
  return p.x() >= b.min.x() + r && p.x() <= b.max.x() - r && p.y() >= b.min.y() + r &&
         p.y() <= b.max.y() - r && p.z() <= b.max.z() - r;
}

bool ModeVisibility::airFree(const Vec3& p) const {
  const double r = airRadius();
  if (!horizontallyInBounds(p) || p.z() < world_.groundHeight() + r) return false;
  return world_.signedDistanceUpTo(p, r, kAir) >= r;
}

bool ModeVisibility::surfaceFree(SurfaceId surface, const Vec3& p) const {
  if (!horizontallyInBounds(p)) return false;
  if (!world_.diskOnSurface(surface, p.head<2>(), query_.footprint_radius)) return false;
  const double r = query_.body_radius + query_.rolling_clearance;
  return world_.signedDistanceUpTo(p, r, surface) >= r;
}

bool ModeVisibility::free(const Vec3& p, SurfaceId label) const {
  return label == kAir ? airFree(p) : surfaceFree(label, p);
}

double ModeVisibility::corridorTop(SurfaceId support) const {
  const double support_z = restingZ(support) - query_.centre_height;
  return support_z + airRadius() + kCorridorSlack;
}

bool ModeVisibility::rollVisible(SurfaceId surface, const Vec3& a, const Vec3& b) const {
  if (!segmentClear(a, b, query_.body_radius + query_.rolling_clearance, surface)) return false;
  // The footprint disk stays supported along the segment: checked at steps of at most half the
  // footprint radius (the endpoints are supported already).
  const double step = std::max(0.5 * query_.footprint_radius, 1e-3);
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  return footprintsSupported(surface, a, (b - a) / n, 1, n - 1);
}

// The footprint disks at check points a + i * step, lo <= i <= hi, all lie on the surface. A disk
// enlarged by half the run, at the run's middle, holds them all when it lies on the surface
// itself; otherwise the run is halved, down to single points (the same answer as testing each).
bool ModeVisibility::footprintsSupported(SurfaceId surface, const Vec3& a, const Vec3& step, int lo,
                                         int hi) const {
  if (lo > hi) return true;
  const double half_run = 0.5 * (hi - lo) * step.norm();
  if (half_run <= kMaxDiskRun) {
    const Vec3 middle = a + step * (0.5 * (lo + hi));
    if (world_.diskOnSurface(surface, middle.head<2>(), query_.footprint_radius + half_run)) {
      return true;
    }
    if (lo == hi) return false;
  }
  const int m = lo + (hi - lo) / 2;
  return footprintsSupported(surface, a, step, lo, m) &&
         footprintsSupported(surface, a, step, m + 1, hi);
}

bool ModeVisibility::segmentClear(const Vec3& a, const Vec3& b, double clearance,
                                  SurfaceId ignore) const {
  return world_.segmentClear(a, b, clearance, ignore);
}

bool ModeVisibility::airSegmentClear(const Vec3& a, const Vec3& b) const {
  const double r = airRadius();
  if (std::min(a.z(), b.z()) < world_.groundHeight() + r) return false;
  return segmentClear(a, b, r, kAir);
}

// A takeoff link: a vertical climb above the resting point (the sphere may touch only its support
// until it is body radius + clearance above it), then a straight flight to the air configuration.
// Above the support's footprint its nearest point is straight below, so the climb ignores it: the
// climb keeps the clearance from it by rising. The corridor ends kCorridorSlack above that height,
// so that the flight from there is clear of the support by more than the clearance, not just equal.
bool ModeVisibility::takeoffShape(const Vec3& s, SurfaceId support, const Vec3& air,
                                  Link& out) const {
  const Vec3 climbed(s.x(), s.y(), std::max(air.z(), corridorTop(support)));
  if (climbed.z() > world_.bounds().max.z() - query_.body_radius) return false;
  out.kind = LinkKind::kTakeoff;
  out.polyline.clear();
  out.polyline.push_back(s);
  out.polyline.push_back(climbed);
  if ((air - climbed).norm() > kSameHeight) out.polyline.push_back(air);
  return true;
}

// The flight is tested first: it is the longest part and the likeliest to be blocked.
bool ModeVisibility::takeoffClear(const Vec3& s, const Vec3& climbed, const Vec3* air,
                                  SurfaceId support) const {
  if (air != nullptr && !airSegmentClear(climbed, *air)) return false;
  const Vec3 lifted(s.x(), s.y(), corridorTop(support));
  if (!segmentClear(s, lifted, query_.body_radius, support)) return false;
  return climbed.z() <= lifted.z() || segmentClear(lifted, climbed, airRadius(), support);
}

std::optional<Link> ModeVisibility::linkShape(const Vec3& a, SurfaceId la, const Vec3& b,
                                              SurfaceId lb) const {
  Link shape;
  if (!linkShapeInto(a, la, b, lb, shape)) return std::nullopt;
  return shape;
}

bool ModeVisibility::linkShapeInto(const Vec3& a, SurfaceId la, const Vec3& b, SurfaceId lb,
                                   Link& out) const {
  const auto straight = [&](LinkKind kind) {
    out.kind = kind;
    out.polyline.clear();
    out.polyline.push_back(a);
    out.polyline.push_back(b);
    return true;
  };
  if (la == kAir && lb == kAir) return query_.can_fly && straight(LinkKind::kFly);
  if (la != kAir && lb != kAir) {
    if (!query_.can_roll || la != lb || std::abs(a.z() - b.z()) > kSameHeight) return false;
    return straight(LinkKind::kRoll);
  }
  if (!query_.can_fly) return false;
  if (lb == kAir) return takeoffShape(a, la, b, out);
  if (!takeoffShape(b, lb, a, out)) return false;
  std::reverse(out.polyline.begin(), out.polyline.end());  // the landing: the takeoff backwards
  out.kind = LinkKind::kLanding;
  return true;
}

bool ModeVisibility::clear(const Link& shape, SurfaceId la, SurfaceId lb) const {
  const Polyline& p = shape.polyline;
  const Vec3& a = p.front();
  const Vec3& b = p.back();
  switch (shape.kind) {
    case LinkKind::kFly:
      return airSegmentClear(a, b);
    case LinkKind::kRoll:
      return rollVisible(la, a, b);
    case LinkKind::kTakeoff:
      return takeoffClear(a, p[1], p.size() > 2 ? &p[2] : nullptr, la);
    case LinkKind::kLanding:  // a takeoff from b travelled backwards
      return takeoffClear(b, p[p.size() - 2], p.size() > 2 ? &p[0] : nullptr, lb);
  }
  return false;
}

std::optional<Link> ModeVisibility::link(const Vec3& a, SurfaceId la, const Vec3& b,
                                         SurfaceId lb) const {
  auto shape = linkShape(a, la, b, lb);
  if (!shape || !clear(*shape, la, lb)) return std::nullopt;
  return shape;
}

double ModeVisibility::deformationMargin(const Vec3& p) const {
  const Aabb& b = world_.bounds();
  const double to_bounds = std::min((p - b.min).minCoeff(), (b.max - p).minCoeff());
  if (to_bounds < 0.0) return -1.0;
  const double r = query_.body_radius;
  const SurfaceId below =
      world_.surfaceAt(Vec3(p.x(), p.y(), p.z() - 0.5 * airRadius()), 0.5 * airRadius());
  // Beyond p the support ignored may change (only the ground's, which ignores nothing, may not):
  // above a top only p itself is known, and the query need not look farther than the radius.
  if (below != kAir && below != kGround) {
    return world_.signedDistanceUpTo(p, r, below) >= r ? 0.0 : -1.0;
  }
  const double margin = world_.signedDistanceUpTo(p, r + kMarginReach, below) - r;
  if (margin < 0.0) return -1.0;
  return std::min({margin, to_bounds, kMarginReach});
}

bool ModeVisibility::surfaceMayBeBelow(const Vec3& a, const Vec3& b) const {
  const double low = std::min(a.z(), b.z()) - airRadius(), high = std::max(a.z(), b.z());
  const Vec2 lo = a.head<2>().cwiseMin(b.head<2>()), hi = a.head<2>().cwiseMax(b.head<2>());
  const std::vector<world::Surface>& surfaces = world_.surfaces();
  return grid_.anyInBox(lo, hi, [&](int i) {
    const world::Surface& s = surfaces[i];
    return s.height >= low && s.height <= high &&
           (s.box.min.head<2>().array() <= hi.array()).all() &&
           (s.box.max.head<2>().array() >= lo.array()).all();
  });
}

bool ModeVisibility::deformationLineFree(const Vec3& a, const Vec3& b, double delta_c) const {
  const Aabb& box = world_.bounds();
  if (!box.contains(a) || !box.contains(b)) return false;  // the bounds are convex
  if (world_.segmentClear(a, b, query_.body_radius, kAir)) return true;
  if (!surfaceMayBeBelow(a, b)) return false;
  const auto free = [this](const Vec3& p) { return deformationMargin(p); };
  return sampledLineFree(a, b, free, delta_c);
}

}  // namespace tensegrone::roadmap
