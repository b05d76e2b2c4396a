#include "map_report.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>

#include "tensegrone/io/map_read.hpp"

namespace tensegrone::cli {

void printMapGrid(const world::OccupancyMap& map) {
  std::cout << "map: " << map.dims().x() << " x " << map.dims().y() << " x " << map.dims().z()
            << " cells of " << map.resolution() << " m, " << map.blockedCells()
            << " blocked (occupied or unknown)\n";
}

void printMapSurfaces(const std::vector<world::MapSurface>& found) {
  std::cout << "surfaces found: " << found.size() << "\n";
  for (const world::MapSurface& s : found)
    std::cout << "  " << std::left << std::setw(12)
              << (s.id == kGround ? "ground" : "map " + std::to_string(s.id)) << std::right
              << std::fixed << std::setprecision(3) << " height " << std::setw(7) << s.height
              << " m, area " << std::setw(9) << std::setprecision(2) << s.area << " m^2, "
              << s.points << " points, x " << s.box.min.x() << ".." << s.box.max.x() << ", y "
              << s.box.min.y() << ".." << s.box.max.y() << "\n";
  std::cout.unsetf(std::ios::fixed);
  std::cout << std::setprecision(6);
}

void printMapInfo(const std::string& file, const Aabb& bounds, const world::MapSettings& settings) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const auto t0 = Clock::now();
  const MapData data = io::readMapFile(file);
  const auto t1 = Clock::now();
  const world::OccupancyMap map = world::OccupancyMap::fromData(data, bounds, settings);
  const auto t2 = Clock::now();
  const auto found = world::findSurfaces(map, world::MapSurfaceSettings{});
  const auto t3 = Clock::now();
  std::cout << "map file: " << file << ", "
            << (data.isCloud() ? std::to_string(data.points.size()) + " points"
                               : std::to_string(data.cells.size()) + " known octree leaves")
            << " (read " << std::fixed << std::setprecision(0) << ms(t0, t1) << " ms, occupancy "
            << ms(t1, t2) << " ms, surfaces " << ms(t2, t3) << " ms)\n";
  std::cout.unsetf(std::ios::fixed);
  printMapGrid(map);
  printMapSurfaces(found);
}

}  // namespace tensegrone::cli
