// tensegrone scan SCENARIO: the simulated scanner of docs/maps.md over the scenario's world; writes
// the point cloud and/or an OctoMap, and lists the surfaces found in the map beside the scenario's.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "map_report.hpp"
#include "scenario_loading.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/map_read.hpp"
#include "tensegrone/world/map_surfaces.hpp"
#include "tensegrone/world/occupancy_map.hpp"
#include "tensegrone/world/scanner.hpp"

namespace tensegrone::cli {
namespace {

struct ScanArgs {
  std::string scenario, cloud, octomap;
  std::vector<std::vector<double>> views;
  world::ScanSettings scan;
  double resolution = 0.1;
  bool ascii = false;
  bool rasterize = false;
};

// The grid an OccupancyMap of `res` lays over `b` (OccupancyMap::fromData): whole cells from the
// resolution's multiple at or below the bounds' corner.
Aabb mapGrid(const Aabb& b, double res) {
  Aabb g;
  for (int a = 0; a < 3; ++a) {
    g.min[a] = std::floor(b.min[a] / res + 1e-9) * res;
    g.max[a] = g.min[a] + res * std::max(2.0, std::ceil((b.max[a] - g.min[a]) / res - 1e-9));
  }
  return g;
}

// The scenario's world itself as an octree (docs/maps.md, Maps without a scan): a cell is occupied
// when its centre lies inside an obstacle, the grid's lowest layer is the ground, the rest is free.
// Cubes far from every obstacle are decided by one distance at their centre, so the cost follows
// the obstacles' surface, not the grid's 10^8 cells.
void writeWorldOctomap(const std::string& path, const world::World& w, double res) {
  const Aabb grid = mapGrid(w.bounds(), res);
  const double ground_top = grid.min.z() + res;
  io::writeOctomap(path, res, grid, [&](const Vec3& lo, const Vec3& hi) {
    const bool cell = hi.x() - lo.x() < 1.5 * res;
    const Vec3 c = 0.5 * (lo + hi);
    if (cell) {
      if (c.z() < ground_top) return io::OctantState::kOccupied;
      return w.signedDistance(c) < 0.0 ? io::OctantState::kOccupied : io::OctantState::kFree;
    }
    if (hi.z() <= ground_top + 1e-9 * res) return io::OctantState::kOccupied;
    if (lo.z() < ground_top - 1e-9 * res) return io::OctantState::kMixed;
    const double half_diagonal = 0.5 * (hi - lo).norm();
    const double d = w.signedDistanceUpTo(c, half_diagonal + res);
    if (d > half_diagonal) return io::OctantState::kFree;
    if (d < -half_diagonal) return io::OctantState::kOccupied;
    return io::OctantState::kMixed;
  });
}

// A map's known cells as an octree, cube by cube: no list of them (10^8 at 0.2 m over 200 x 200 x
// 20 m).
void writeMapOctomap(const std::string& path, const world::OccupancyMap& map) {
  const double res = map.resolution();
  const Aabb grid{map.origin(), map.origin() + res * map.dims().cast<double>()};
  io::writeOctomap(path, res, grid, [&](const Vec3& lo, const Vec3& hi) {
    if (hi.x() - lo.x() >= 1.5 * res) return io::OctantState::kMixed;
    const Eigen::Vector3i c = map.cellOf(0.5 * (lo + hi));
    switch (map.state(c.x(), c.y(), c.z())) {
      case world::CellState::kFree:
        return io::OctantState::kFree;
      case world::CellState::kOccupied:
        return io::OctantState::kOccupied;
      default:
        return io::OctantState::kUnknown;
    }
  });
}

int runScan(ScanArgs a) {
  refuseToOverwriteInputs({a.cloud, a.octomap}, {a.scenario});
  const CheckedScenario c = loadCheckedScenario(a.scenario);
  const Aabb& b = c.world.bounds();
  if (a.rasterize) {
    if (a.octomap.empty()) throw InputError("--rasterize writes an OctoMap: give --octomap");
    writeWorldOctomap(a.octomap, c.world, a.resolution);
    std::cout << "octomap: the scenario's world at " << a.resolution << " m, no scan\n";
    return kExitOk;
  }
  for (const auto& v : a.views) {
    if (v.size() != 3) throw InputError("--view needs x,y,z");
    a.scan.viewpoints.emplace_back(v[0], v[1], v[2]);
  }
  if (a.scan.viewpoints.empty())  // one view over the middle, three quarters up
    a.scan.viewpoints.push_back(Vec3(0.5 * (b.min.x() + b.max.x()), 0.5 * (b.min.y() + b.max.y()),
                                     b.min.z() + 0.75 * b.size().z()));
  const world::Scan scan = world::simulateScan(c.world, a.scan);
  std::cout << "scan: " << scan.points.size() << " points from " << a.scan.viewpoints.size()
            << " viewpoints (step " << a.scan.step_deg << " deg, noise " << a.scan.range_noise_m
            << " m, dropout " << a.scan.dropout << ", seed " << a.scan.seed << ")\n";
  if (scan.points.empty())
    throw InputError("the scan saw nothing: are the viewpoints inside the bounds and free?");
  // The origins for world.map: a viewpoint inside an obstacle or outside the bounds saw nothing,
  // and listed it would be credited with returns it never had.
  std::vector<bool> saw(a.scan.viewpoints.size(), false);
  for (int v : scan.viewpoint) saw[static_cast<std::size_t>(v)] = true;
  std::cout << "sensor_origins: [";
  bool first = true;
  for (std::size_t v = 0; v < saw.size(); ++v) {
    if (!saw[v]) continue;
    const Vec3& o = a.scan.viewpoints[v];
    std::cout << (first ? "" : ", ") << "[" << o.x() << ", " << o.y() << ", " << o.z() << "]";
    first = false;
  }
  std::cout << "]\n";
  if (!a.cloud.empty())
    io::writePointCloud(a.cloud, scan.points,
                        a.ascii ? io::CloudEncoding::kAscii : io::CloudEncoding::kBinary);
  MapData d;
  d.format = MapFormat::kPcd;
  d.file = "scan";
  d.points = scan.points;
  world::MapSettings ms;
  ms.resolution_m = a.resolution;
  ms.sensor_origins = a.scan.viewpoints;
  ms.max_range_m = a.scan.max_range_m;
  ms.sensor_step_deg = std::min(a.scan.step_deg, 10.0);
  const world::OccupancyMap map = world::OccupancyMap::fromData(d, b, ms, scan.viewpoint);
  std::cout << "map: " << map.dims().x() << " x " << map.dims().y() << " x " << map.dims().z()
            << " cells of " << map.resolution() << " m, " << map.blockedCells()
            << " blocked (occupied or unknown)\n";
  if (!a.octomap.empty()) writeMapOctomap(a.octomap, map);
  printMapSurfaces(world::findSurfaces(map, world::MapSurfaceSettings{}));
  return kExitOk;
}

const bool registered = registerCommand(
    {"scan",
     "simulate a range scanner in a scenario's world; write the cloud and an OctoMap "
     "(docs/maps.md)",
     [](CLI::App& sub) {
       auto a = std::make_shared<ScanArgs>();
       sub.add_option("scenario", a->scenario, "scenario file")->required();
       sub.add_option("--view", a->views, "a viewpoint x,y,z (repeat; default: over the middle)")
           ->delimiter(',');
       sub.add_option("--step-deg", a->scan.step_deg, "angle between rays")
           ->check(CLI::Range(0.05, 30.0));
       sub.add_option("--noise", a->scan.range_noise_m, "range noise, m (std. dev.)")
           ->check(CLI::Range(0.0, 1.0));
       sub.add_option("--dropout", a->scan.dropout, "probability a return is lost")
           ->check(CLI::Range(0.0, 1.0));
       sub.add_option("--max-range", a->scan.max_range_m, "m")->check(CLI::Range(0.1, 1e4));
       sub.add_option("--seed", a->scan.seed, "random seed");
       sub.add_option("--resolution", a->resolution, "map cell, m")->check(CLI::Range(0.005, 10.0));
       sub.add_option("--cloud", a->cloud, "write the points (.pcd, .ply, .xyz)");
       sub.add_option("--octomap", a->octomap, "write the map (.bt, .ot)");
       sub.add_flag("--rasterize", a->rasterize,
                    "write the world itself as the OctoMap, no scan (docs/maps.md)");
       sub.add_flag("--ascii", a->ascii, "write the cloud as text (PCD, PLY)");
       return [a]() { return runScan(*a); };
     }});

}  // namespace
}  // namespace tensegrone::cli
