#include "tensegrone/roadmap/visibility.hpp"

#include <algorithm>
#include <cmath>

#include "tensegrone/world/world.hpp"

namespace tensegrone::roadmap {
namespace {

constexpr double kSameHeight = 1e-9;
/// How far beyond the body radius a UVD margin looks (a longer look costs more per query).
constexpr double kMarginReach = 2.0;
/// The climb corridor's top lies this far above support + body radius + aerial clearance (m).
constexpr double kCorridorSlack = 1e-3;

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
    : world_(world), query_(query), highest_surface_(world.groundHeight()) {
  for (const world::Surface& s : world.surfaces())
    highest_surface_ = std::max(highest_surface_, s.height);
}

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

bool ModeVisibility::rollVisible(SurfaceId surface, const Vec3& a, const Vec3& b) const {
  if (std::abs(a.z() - b.z()) > kSameHeight) return false;
  if (!world_.segmentClear(a, b, query_.body_radius + query_.rolling_clearance, surface)) {
    return false;
  }
  // The footprint disk stays supported along the segment: checked at steps of at most half the
  // footprint radius (the endpoints are supported already).
  const double step = std::max(0.5 * query_.footprint_radius, 1e-3);
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  for (int i = 1; i < n; ++i) {
    const Vec3 p = a + (b - a) * (static_cast<double>(i) / n);
    if (!world_.diskOnSurface(surface, p.head<2>(), query_.footprint_radius)) return false;
  }
  return true;
}

bool ModeVisibility::airSegmentClear(const Vec3& a, const Vec3& b) const {
  const double r = airRadius();
  if (std::min(a.z(), b.z()) < world_.groundHeight() + r) return false;
  return world_.segmentClear(a, b, r, kAir);
}

// A takeoff link: a vertical climb above the resting point (the sphere may touch only its support
// until it is body radius + clearance above it), then a straight flight to the air configuration.
// Above the support's footprint its nearest point is straight below, so the climb ignores it: the
// climb keeps the clearance from it by rising. The corridor ends kCorridorSlack above that height,
// so that the flight from there is clear of the support by more than the clearance, not just equal.
std::optional<Link> ModeVisibility::takeoff(const Vec3& s, SurfaceId support,
                                            const Vec3& air) const {
  const double support_z = restingZ(support) - query_.centre_height;
  const double corridor_top = support_z + airRadius() + kCorridorSlack;
  const Vec3 climbed(s.x(), s.y(), std::max(air.z(), corridor_top));
  if (climbed.z() > world_.bounds().max.z() - query_.body_radius) return std::nullopt;
  const Vec3 lifted(s.x(), s.y(), corridor_top);
  if (!world_.segmentClear(s, lifted, query_.body_radius, support)) return std::nullopt;
  if (climbed.z() > lifted.z() && !world_.segmentClear(lifted, climbed, airRadius(), support)) {
    return std::nullopt;
  }
  Link link{LinkKind::kTakeoff, {s, climbed}};
  if ((air - climbed).norm() > kSameHeight) {
    if (!airSegmentClear(climbed, air)) return std::nullopt;
    link.polyline.push_back(air);
  }
  return link;
}

std::optional<Link> ModeVisibility::link(const Vec3& a, SurfaceId la, const Vec3& b,
                                         SurfaceId lb) const {
  if (la == kAir && lb == kAir) {
    if (!query_.can_fly || !airSegmentClear(a, b)) return std::nullopt;
    return Link{LinkKind::kFly, {a, b}};
  }
  if (la != kAir && lb != kAir) {
    if (!query_.can_roll || la != lb || !rollVisible(la, a, b)) return std::nullopt;
    return Link{LinkKind::kRoll, {a, b}};
  }
  if (!query_.can_fly) return std::nullopt;
  if (lb == kAir) return takeoff(a, la, b);
  const auto up = takeoff(b, lb, a);
  if (!up) return std::nullopt;
  return reversed(*up);
}

double ModeVisibility::deformationMargin(const Vec3& p) const {
  const Aabb& b = world_.bounds();
  const double to_bounds = std::min((p - b.min).minCoeff(), (b.max - p).minCoeff());
  if (to_bounds < 0.0) return -1.0;
  const double r = query_.body_radius;
  const double look = r + kMarginReach;
  const SurfaceId below =
      world_.surfaceAt(Vec3(p.x(), p.y(), p.z() - 0.5 * airRadius()), 0.5 * airRadius());
  const double margin = world_.signedDistanceUpTo(p, look, below) - r;
  if (margin < 0.0) return -1.0;
  // Beyond p the support ignored may change (only the ground's, which ignores nothing, may not).
  if (below != kAir && below != kGround) return 0.0;
  return std::min({margin, to_bounds, kMarginReach});
}

}  // namespace tensegrone::roadmap
