#pragma once
// The world: obstacles with a spatial index, exact distance and segment queries, rollable surfaces.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/voxel_grid.hpp"

namespace tensegrone::world {

class OccupancyMap;
struct MapSurface;

using tensegrone::kMapSurfaceBase;  // core/scenario.hpp: a map top's surface id

/// A rollable surface: the ground, or a component of rollable tops at one height whose footprints
/// touch or overlap (labeled by the smallest obstacle index, docs/scenario.md).
struct Surface {
  SurfaceId id = kGround;
  double height = 0.0;
  std::vector<int> obstacles;  ///< the tops it is made of (empty for the ground)
  double area = 0.0;           ///< m^2 of footprint (ground: bounds minus what stands on it)
  Aabb box;                    ///< xy extent (z = height)
};

/// The obstacles near a region, prepared for many exact distance queries inside it
/// (World::nearby): cheaper than the world's own queries when a body is tested point by point.
class Nearby {
 public:
  /// The least signed distance from p to the set; +inf when it is empty.
  double distance(const Vec3& p) const {
    double d = std::numeric_limits<double>::infinity();
    for (const PreparedObstacle* o : shapes_) d = std::min(d, o->distance(p));
    return d;
  }
  /// The shapes of the set, each with its exact signed distance and closest point.
  const std::vector<const PreparedObstacle*>& shapes() const { return shapes_; }
  /// What shape i is, for messages ("obstacle 3", or a map's occupied cells).
  std::string name(std::size_t i) const;

 private:
  friend class World;
  std::vector<const PreparedObstacle*> shapes_;
  std::vector<int> index_;               ///< obstacle index, -1 for a run of map cells
  std::vector<PreparedObstacle> owned_;  ///< the runs of map cells, as boxes
};

/// The footprint of something standing on the ground (World::standingFootprints): an xy outline
/// extruded from the ground up to its top.
struct Footprint {
  Obstacle shape;  ///< a box, cylinder or prism whose top footprint is the outline
  Aabb box;        ///< its bounding box
  /// Signed distance in the plane from xy to the outline (negative inside).
  double signedDistance(const Vec2& xy) const { return footprintSignedDistance(shape, xy); }
};

class World {
 public:
  /// Builds the spatial index and labels the surface components; with `spec.map`, the occupancy
  /// of its file over the bounds and the surfaces found in it (docs/maps.md).  @pre spec is valid.
  /// @throws InputError naming the map file when no point or known cell of it lies in the bounds.
  explicit World(WorldSpec spec);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const WorldSpec& spec() const;
  const Aabb& bounds() const;
  double groundHeight() const { return bounds().min.z(); }
  /// The map's occupancy, nullptr without `world.map`.
  const OccupancyMap* map() const;
  /// The surfaces found in the map (the ground first when found), empty without one.
  const std::vector<MapSurface>& mapSurfaces() const;
  /// The analytic obstacles, for drawing and reports only: every geometric question goes through
  /// the queries below, which also answer for what is not a shape.
  const std::vector<Obstacle>& shapes() const { return spec().obstacles; }

  /// Exact signed distance to the nearest obstacle (ground and bounds not included); +inf without
  /// obstacles. Obstacles of `ignore` (a surface component) are skipped. `nearest` receives its
  /// index.
  double signedDistance(const Vec3& p, SurfaceId ignore = kAir, int* nearest = nullptr) const;
  /// Like signedDistance but may stop early: the result is exact when < max_dist, else >= max_dist.
  double signedDistanceUpTo(const Vec3& p, double max_dist, SurfaceId ignore = kAir) const;
  /// True when every point of segment ab keeps `clearance` (>= 0) from every obstacle (not
  /// `ignore`'s) and lies outside it. Exact up to rounding for boxes, spheres and prisms; for
  /// cylinders a segment may be called clear when its least distance is within 1e-10 m below the
  /// clearance. With clearance 0 a segment touching an obstacle is not clear.
  bool segmentClear(const Vec3& a, const Vec3& b, double clearance, SurfaceId ignore = kAir) const;
  /// Obstacle indices whose bounding boxes meet `box` (ascending), from the spatial index.
  std::vector<int> obstaclesInBox(const Aabb& box) const;
  /// Fills `out` with the obstacles whose bounding boxes meet `box`, but those of `ignore`'s
  /// component: every obstacle within d of a point p of `box` is in it when p grown by d stays
  /// inside `box`.
  void nearby(const Aabb& box, SurfaceId ignore, Nearby* out) const;
  /// The highest top (bounding box) of the obstacles whose bounding boxes meet `box`; -inf when
  /// none does.
  double topIn(const Aabb& box) const;
  /// The footprints of what stands on the ground (its bottom within 1e-9 m of it) and reaches
  /// `min_top` above it; spheres have none.
  std::vector<Footprint> standingFootprints(double min_top) const;
  /// Sets occ[grid.index(v)] = 1 for every voxel v whose centre lies strictly inside an obstacle
  /// (occ holds grid.size() entries). False when `stop` expired first.
  bool markOccupied(const VoxelGrid& grid, std::vector<std::uint8_t>& occ,
                    const Termination& stop) const;

  /// The ground first (when rollable), then components in order of their smallest obstacle index.
  const std::vector<Surface>& surfaces() const;
  /// nullptr when `id` names no rollable surface. Any obstacle index of a component names it (as
  /// `on: k` does in a scenario); this holds for every SurfaceId argument below.
  const Surface* surface(SurfaceId id) const;
  /// The height of surface `id`; the ground's for kGround (rollable or not) and for ids that name
  /// no rollable surface.
  double surfaceHeight(SurfaceId id) const;
  /// The component holding obstacle k's top, or kAir when that top is not rollable.
  SurfaceId surfaceOfObstacle(int k) const;
  /// True when xy lies in the surface's footprint (ground: inside the bounds).
  bool onSurface(SurfaceId id, const Vec2& xy) const;
  /// True when the whole disk of radius r at xy lies on the surface. Ground: inside the bounds and
  /// at least r from every footprint standing on the ground; a top: inside the union of its
  /// footprints (exact: no piece of the union's outline nearer than r; seams under 2e-6 m do not
  /// count).
  bool diskOnSurface(SurfaceId id, const Vec2& xy, double r) const;
  /// The surface a point rests on: within `tol` of its height and in its footprint; kAir otherwise.
  /// Tops win over the ground.
  SurfaceId surfaceAt(const Vec3& p, double tol = 1e-6) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tensegrone::world
