// tensegrone scan SCENARIO: the simulated scanner of docs/maps.md over the scenario's world; writes
// the point cloud and/or an OctoMap, and lists the surfaces found in the map beside the scenario's.
#include <algorithm>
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
};

int runScan(ScanArgs a) {
  refuseToOverwriteInputs({a.cloud, a.octomap}, {a.scenario});
  const CheckedScenario c = loadCheckedScenario(a.scenario);
  const Aabb& b = c.world.bounds();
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
  if (!a.octomap.empty()) io::writeOctomap(a.octomap, map.knownCells(), map.resolution());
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
       sub.add_flag("--ascii", a->ascii, "write the cloud as text (PCD, PLY)");
       return [a]() { return runScan(*a); };
     }});

}  // namespace
}  // namespace tensegrone::cli
