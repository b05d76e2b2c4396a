#pragma once
// Internal: the World's state, shared by world.cpp (distances, segments) and surfaces.cpp.
#include <vector>

#include "tensegrone/world/detail/footprint.hpp"
#include "tensegrone/world/detail/spatial_index.hpp"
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

  /// Obstacles whose xy bounding boxes meet [lo, hi], ascending.
  std::vector<int> inRectangle(const Vec2& lo, const Vec2& hi) const;
  /// The component named by id (any obstacle of it), or -1 for the ground / no component.
  int slotOf(SurfaceId id) const;
};

/// Labels the ground and the components of rollable tops (union-find), with their areas.
void labelSurfaces(WorldState& w);
}  // namespace detail

struct World::Impl : detail::WorldState {};

}  // namespace tensegrone::world
