#pragma once
// What the commands print about a map: its grid and the surfaces found in it (docs/maps.md).
#include <string>
#include <vector>

#include "tensegrone/world/map_surfaces.hpp"
#include "tensegrone/world/occupancy_map.hpp"

namespace tensegrone::cli {

void printMapGrid(const world::OccupancyMap& map);
void printMapSurfaces(const std::vector<world::MapSurface>& found);

/// tensegrone info SCENARIO --map FILE: reads the map, builds its occupancy over the scenario's
/// bounds, lists what it found with the time each step took. @throws InputError.
void printMapInfo(const std::string& file, const Aabb& bounds, const world::MapSettings& settings);

}  // namespace tensegrone::cli
