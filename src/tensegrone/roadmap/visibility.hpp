#pragma once
// Visibility per mode (paper Sec. 3): which straight links the robot can travel between two labeled
// configurations, and what they cost by the energy model.
#include <optional>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/roadmap/roadmap.hpp"
#include "tensegrone/roadmap/surface_grid.hpp"

namespace tensegrone::roadmap {

using Polyline = std::vector<Vec3>;

/// A roll link stays on one surface; a fly link joins two air configurations; a takeoff link
/// climbs vertically from a surface and flies on to an air configuration; a landing link reverses
/// it.
enum class LinkKind { kRoll, kFly, kTakeoff, kLanding };

struct Link {
  LinkKind kind = LinkKind::kRoll;
  Polyline polyline;  ///< from the first configuration to the second
};

/// Energy of travelling `polyline` in order as `kind` (Sec. 3 edge costs): rolling and flying per
/// metre, climbing per metre of rise in flight, one takeoff or landing per switch.
double travelCost(LinkKind kind, const Polyline& polyline, const EnergyModel& energy);
/// The same link travelled backwards (a takeoff becomes a landing).
Link reversed(const Link& link);
double polylineLength(const Polyline& polyline);

class ModeVisibility {
 public:
  /// Keeps references: `world` and `query` must outlive this object.
  ModeVisibility(const world::World& world, const RoadmapQuery& query);

  /// Body-centre height of a configuration resting on `surface`.
  double restingZ(SurfaceId surface) const;
  /// The body sphere plus aerial clearance is clear of obstacles, the ground and the bounds.
  bool airFree(const Vec3& p) const;
  /// Resting on `surface` at p: footprint disk supported, body clear (its support ignored), in
  /// bounds.
  bool surfaceFree(SurfaceId surface, const Vec3& p) const;
  bool free(const Vec3& p, SurfaceId label) const;
  /// The link from (a, la) to (b, lb) when the robot can travel it, else nothing.
  std::optional<Link> link(const Vec3& a, SurfaceId la, const Vec3& b, SurfaceId lb) const;
  /// The shape the link from (a, la) to (b, lb) would have (kind and polyline), when the robot's
  /// modes and the labels allow one, without any clearance test: link() is this plus clear().
  std::optional<Link> linkShape(const Vec3& a, SurfaceId la, const Vec3& b, SurfaceId lb) const;
  /// As linkShape, into `out` (its polyline's storage reused); false when there is no link shape.
  bool linkShapeInto(const Vec3& a, SurfaceId la, const Vec3& b, SurfaceId lb, Link& out) const;
  /// The clearance tests of a shape from linkShape() between (a, la) and (b, lb).
  bool clear(const Link& shape, SurfaceId la, SurfaceId lb) const;
  /// The point test of the UVD check lines (Alg. 4), looser than a link: the body sphere inside the
  /// bounds and clear of obstacles, ignoring a surface right below it (within the climb corridor).
  /// A free-space margin as uvdDeformable wants it (negative when not free).
  double deformationMargin(const Vec3& p) const;
  /// A whole UVD check line from a to b: free when deformationMargin is non-negative at its points
  /// t_c = 0, delta_c, ..., 1. Decided by one exact segment test (the body sphere clear of every
  /// obstacle along the whole line: then every point is free) when that test passes, or when no
  /// surface but the ground can lie below the line (then the exact test's "blocked" stands, a
  /// stricter verdict than the samples'); otherwise point by point.
  bool deformationLineFree(const Vec3& a, const Vec3& b, double delta_c) const;

  double airRadius() const { return query_.body_radius + query_.aerial_clearance; }
  const RoadmapQuery& query() const { return query_; }
  const world::World& world() const { return world_; }
  /// The surfaces binned by their boxes grown by kSurfaceGridMargin (the sampler's θ_local at
  /// most).
  const SurfaceGrid& surfaceGrid() const { return grid_; }
  static constexpr double kSurfaceGridMargin = 1.0;

 private:
  bool horizontallyInBounds(const Vec3& p) const;
  /// A surface other than the ground may lie below some point of segment ab within the air
  /// radius (deformationMargin's `below`).
  bool surfaceMayBeBelow(const Vec3& a, const Vec3& b) const;
  /// Top of the climb corridor above a resting point on `support`.
  double corridorTop(SurfaceId support) const;
  bool rollVisible(SurfaceId surface, const Vec3& a, const Vec3& b) const;
  bool footprintsSupported(SurfaceId surface, const Vec3& a, const Vec3& step, int lo,
                           int hi) const;
  bool airSegmentClear(const Vec3& a, const Vec3& b) const;
  /// World::segmentClear (exact).
  bool segmentClear(const Vec3& a, const Vec3& b, double clearance, SurfaceId ignore) const;
  /// The takeoff from s on `support` to `air` into out (resting point first); false when the
  /// climb would leave the bounds.
  bool takeoffShape(const Vec3& s, SurfaceId support, const Vec3& air, Link& out) const;
  /// The clearance tests of a takeoff resting at s, climbing to `climbed`, flying on to *air (none:
  /// the climb ends at the air configuration).
  bool takeoffClear(const Vec3& s, const Vec3& climbed, const Vec3* air, SurfaceId support) const;

  const world::World& world_;
  const RoadmapQuery& query_;
  SurfaceGrid grid_;
};

}  // namespace tensegrone::roadmap
