#pragma once
// Internal: the World's state, shared by world.cpp (distances, segments) and surfaces.cpp.
#include <memory>
#include <vector>

#include "tensegrone/world/detail/footprint.hpp"
#include "tensegrone/world/detail/spatial_index.hpp"
#include "tensegrone/world/map_surfaces.hpp"
#include "tensegrone/world/occupancy_map.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::world {

namespace detail {

/// What World::Impl holds (Impl itself is private to World).
struct WorldState {
  WorldSpec spec;
  std::vector<detail::Rotation2> rotation;  ///< per obstacle
  std::vector<PreparedObstacle> prepared;   ///< per obstacle, for distance queries
  detail::SpatialIndex index;
  std::vector<Surface> surfaces;
  std::vector<SurfaceId> component;  ///< per obstacle: its top's component, or kAir
  std::vector<int> slot;             ///< per component id (= obstacle index): index in surfaces, -1
  std::vector<char> on_ground;       ///< per obstacle: stands on the ground (z_min within 1e-6)
  std::shared_ptr<const OccupancyMap> map;  ///< world.map's occupancy, when given
  std::vector<MapSurface> map_surfaces;     ///< found in it, the ground first when found
  std::vector<int> map_column;          ///< per map column i + nx j: the map top on it (index in
                                        ///< map_surfaces), or -1
  std::vector<char> map_ground_column;  ///< per map column: the map's ground is on it
  std::vector<int> map_top;             ///< per map top label: index in map_surfaces
  std::vector<int> map_slot;            ///< per map top label: index in surfaces
  int map_ground = -1;  ///< index of the map's ground in map_surfaces, -1 when not found

  /// Obstacles whose xy bounding boxes meet [lo, hi], ascending.
  std::vector<int> inRectangle(const Vec2& lo, const Vec2& hi) const;
  /// The component named by id (any obstacle of it), or -1 for the ground / no component.
  int slotOf(SurfaceId id) const;
  /// The map top's index in map_surfaces for a surface id, -1 when id names none.
  int mapTopOf(SurfaceId id) const;
  /// The lowest map layer queries ignoring `ignore` look at: above a map top's support plane.
  int mapFloor(SurfaceId ignore) const;
  /// The map column (i + nx j) holding xy, -1 outside the grid.
  long mapColumnAt(const Vec2& xy) const;
  /// True when map surface `index` (the ground or a top) lies on column `col` (>= 0).
  bool mapSurfaceOn(int index, long col) const {
    return index == map_ground ? map_ground_column[col] != 0 : map_column[col] == index;
  }
  /// True when every map column the open disk (xy, r) meets carries map surface `index`.
  bool diskOnMapSurface(int index, const Vec2& xy, double r) const;
};

/// Labels the ground and the components of rollable tops (union-find), with their areas.
void labelSurfaces(WorldState& w);
}  // namespace detail

struct World::Impl : detail::WorldState {};

}  // namespace tensegrone::world
