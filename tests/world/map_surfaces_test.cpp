// Rollable surfaces found in scanned maps against the analytic tops of the worlds scanned.
#include <gtest/gtest.h>

#include <cmath>

#include "tensegrone/core/map_data.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/world/map_surfaces.hpp"
#include "tensegrone/world/occupancy_map.hpp"
#include "tensegrone/world/scanner.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

// Scans from above (as a drone would) at `res` with 2 cm noise and finds the surfaces.
std::vector<MapSurface> scanSurfaces(const World& w, const std::vector<Vec3>& views, double res) {
  ScanSettings st;
  st.viewpoints = views;
  st.step_deg = 0.7;
  st.max_elevation_deg = 10.0;
  st.dropout = 0.05;
  st.max_range_m = 12.0;  // OctoMap's ray casting costs the rays' length: keep the test quick
  Scan scan = simulateScan(w, st);
  MapData d;
  d.format = MapFormat::kPly;
  d.file = "scan.ply";
  d.points = scan.points;
  MapSettings ms;
  ms.resolution_m = res;
  ms.sensor_origins = views;
  ms.max_range_m = st.max_range_m;
  ms.sensor_step_deg = st.step_deg;
  OccupancyMap m = OccupancyMap::fromData(d, w.bounds(), ms, scan.viewpoint);
  return findSurfaces(m, MapSurfaceSettings{});
}

// Every analytic rollable top is found once, at its height to a few mm, with its area to a cell's
// rim; no surface is found where the truth has no flat top.
void expectTopsMatch(const World& w, const std::vector<MapSurface>& found, double res) {
  ASSERT_FALSE(found.empty());
  int matched = 0;
  for (const Surface& top : w.surfaces()) {
    if (top.id == kGround) continue;
    Vec2 c = 0.5 * (top.box.min + top.box.max).head<2>();
    int hits = 0;
    for (const MapSurface& s : found) {
      if (s.id == kGround || std::abs(s.height - top.height) > 0.2) continue;
      if ((c.array() < s.box.min.head<2>().array()).any() ||
          (c.array() > s.box.max.head<2>().array()).any())
        continue;
      ++hits;
      EXPECT_NEAR(s.height, top.height, 0.005) << "top of obstacle " << top.id;
      EXPECT_NEAR(s.area, top.area, 4 * res * std::sqrt(top.area) + 2 * res * res)
          << "top of obstacle " << top.id;
    }
    EXPECT_EQ(hits, 1) << "top of obstacle " << top.id;
  }
  // A map cannot know which tops a scenario calls rollable: every surface found must be some flat
  // top (rollable or not) at its height, over its footprint.
  for (const MapSurface& s : found) {
    if (s.id == kGround) continue;
    Vec2 c = 0.5 * (s.box.min + s.box.max).head<2>();
    bool real = false;
    for (const Obstacle& o : w.shapes())
      real =
          real || (std::abs(topHeight(o) - s.height) < 0.01 && footprintSignedDistance(o, c) < 0.0);
    EXPECT_TRUE(real) << "a surface at height " << s.height << " that no obstacle has";
    ++matched;
  }
  EXPECT_GE(matched, 1);
}

TEST(MapSurfaces, ThePlateauScenariosTopsAreFoundFromAScan) {
  Scenario sc =
      io::readScenarioFile(std::string(TENSEGRONE_SOURCE_DIR) + "/scenarios/plateau.yaml");
  World w(sc.world);
  std::vector<Vec3> views{{20, 20, 7.5}, {9, 21, 5}, {5, 5, 6}, {25, 8, 7}};
  for (double res : {0.1, 0.2}) expectTopsMatch(w, scanSurfaces(w, views, res), res);
}

TEST(MapSurfaces, RandomRollableBoxesAreFoundWithTheirHeights) {
  Rng rng(21);
  for (int trial = 0; trial < 2; ++trial) {
    WorldSpec s;
    s.bounds = Aabb{Vec3(0, 0, 0), Vec3(16, 16, 6)};
    std::vector<Vec3> views;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Vec3 c(2.5 + 5.5 * i, 2.5 + 5.5 * j, 0.0);
        double h = rng.uniform(0.3, 3.0), size = rng.uniform(1.6, 3.0);
        if ((i + j + trial) % 2 != 0) continue;  // a view over each box only
        s.obstacles.push_back(
            testing::makeBox(Vec3(c.x(), c.y(), h / 2), Vec3(size, size * 0.8, h), 0.0, true));
        views.push_back(Vec3(c.x() + 2.5, c.y() + 2.5, 5.5));
      }
    World w(s);
    expectTopsMatch(w, scanSurfaces(w, views, 0.1), 0.1);
  }
}

}  // namespace
}  // namespace tensegrone::world
