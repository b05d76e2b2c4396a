#pragma once
// Rollable surfaces found in an occupancy map (docs/maps.md): the ground and every horizontal top
// wide enough for the body, as connected components of top cells by height.
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::world {

class OccupancyMap;

struct MapSurfaceSettings {
  double step_m = 0.06;        ///< neighbouring top cells whose heights differ by more are apart
  double max_slope_deg = 5.0;  ///< a component whose fitted plane tilts more is not rollable
  double min_radius_m = 0.3;   ///< a top must hold a disk this wide (the resting body's footprint)
};

/// A surface found in a map. Tops are labeled 0, 1, ... in grid order of their first cell (z, then
/// y, then x); the ground is kGround.
struct MapSurface {
  SurfaceId id = kGround;
  double height = 0.0;     ///< the median of its points' heights (cell centres without points)
  double area = 0.0;       ///< m^2: its cells' footprint
  double radius = 0.0;     ///< the widest disk it holds, on its cells' centres (tops only)
  int points = 0;          ///< points its height came from
  Aabb box;                ///< xy extent of its cells (z = height)
  std::vector<int> cells;  ///< column indices i + j * nx of its cells
};

/// The ground (cells of the lowest layer with a return and known free space above; first, when
/// there is any) and the tops: occupied cells under one that is not an obstacle (known free, or
/// unknown under `unknown: free`), above the lowest layer.
std::vector<MapSurface> findSurfaces(const OccupancyMap& map, const MapSurfaceSettings& settings);

}  // namespace tensegrone::world
