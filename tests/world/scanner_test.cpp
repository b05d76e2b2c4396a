// The scanner simulation against the exact world, and the maps it makes against the world it
// scanned.
#include <gtest/gtest.h>

#include <cmath>

#include "tensegrone/core/map_data.hpp"
#include "tensegrone/world/occupancy_map.hpp"
#include "tensegrone/world/scanner.hpp"
#include "tensegrone/world/world.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

using testing::makeBox;
using testing::makeCylinder;

World yard() {
  WorldSpec s;
  s.bounds = Aabb{Vec3(0, 0, 0), Vec3(12, 12, 5)};
  s.obstacles = {makeBox(Vec3(4, 4, 1), Vec3(2, 3, 2), 20.0, true),
                 makeCylinder(Vec2(8, 8), 1.0, 0.0, 3.0),
                 makeBox(Vec3(9, 3, 0.6), Vec3(2, 2, 1.2), 0.0, true)};
  return World(s);
}

TEST(Scanner, RaysStopAtTheExactSurface) {
  World w = yard();
  // Straight at the cylinder's side from x = 2 at z = 1: it begins at x = 7.
  EXPECT_NEAR(castRay(w, Vec3(2, 8, 1), Vec3(1, 0, 0), 50.0), 5.0, 1e-5);
  EXPECT_LT(castRay(w, Vec3(2, 11, 1), Vec3(1, 0, 0), 50.0), 0.0);  // misses everything
  ScanSettings st;
  st.viewpoints = {Vec3(1, 1, 2), Vec3(11, 11, 4)};
  st.step_deg = 2.0;
  st.range_noise_m = 0.0;
  Scan scan = simulateScan(w, st);
  ASSERT_GT(scan.points.size(), 5000u);
  for (const Vec3& p : scan.points) {
    bool on_ground = std::abs(p.z() - w.groundHeight()) < 1e-9;
    EXPECT_TRUE(on_ground || std::abs(w.signedDistance(p)) < 2e-6) << p.transpose();
  }
}

TEST(Scanner, SeededNoiseAndDropoutAreDeterministic) {
  World w = yard();
  ScanSettings st;
  st.viewpoints = {Vec3(1, 1, 2)};
  st.step_deg = 3.0;
  st.dropout = 0.2;
  Scan a = simulateScan(w, st), b = simulateScan(w, st);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]);
  st.dropout = 0.0;
  Scan full = simulateScan(w, st);
  double kept = static_cast<double>(a.points.size()) / static_cast<double>(full.points.size());
  EXPECT_NEAR(kept, 0.8, 0.03);
  // Range noise of 2 cm: the points' distance to the surface has about that spread.
  double sum2 = 0.0;
  int n = 0;
  for (const Vec3& p : a.points)
    if (p.z() > 0.1) sum2 += std::pow(w.signedDistance(p), 2), ++n;
  ASSERT_GT(n, 100);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.006);
}

// What the map of a scan must never do: call free what is inside an obstacle. Its distances may be
// shorter than the truth (unknown space counts as blocked) but never longer than the truth plus a
// cell's diagonal and the noise.
TEST(Scanner, MapsOfAScanNeverSeeLessObstacleThanTheTruth) {
  World w = yard();
  ScanSettings st;
  st.viewpoints = {Vec3(1, 1, 2), Vec3(11, 11, 4), Vec3(11, 1, 3), Vec3(1, 11, 4.5)};
  st.step_deg = 1.0;
  Scan scan = simulateScan(w, st);
  MapData d;
  d.format = MapFormat::kPcd;
  d.file = "yard.pcd";
  d.points = scan.points;
  MapSettings ms;
  ms.resolution_m = 0.2;
  ms.sensor_origins = st.viewpoints;
  OccupancyMap m = OccupancyMap::fromData(d, w.bounds(), ms, scan.viewpoint);
  const double slack = std::sqrt(3.0) * 0.2 + 3 * st.range_noise_m;
  Rng rng(5);
  int free_seen = 0, open_low = 0;
  for (int q = 0; q < 3000; ++q) {
    Vec3 p(rng.uniform(0, 12), rng.uniform(0, 12), rng.uniform(0.2, 5));
    double truth = w.signedDistance(p), mapped = m.signedDistance(p);
    EXPECT_LE(mapped, truth + slack) << p.transpose();
    if (truth < 0) {
      EXPECT_LE(mapped, slack) << "inside an obstacle, the map says free: " << p.transpose();
    }
    if (p.z() < 2.5 && truth > 1.0) {  // below the viewpoints, where rays pass: mostly known free
      ++open_low;
      free_seen += mapped > 0.5 ? 1 : 0;
    }
  }
  ASSERT_GT(open_low, 300);
  EXPECT_GT(free_seen, open_low / 3);  // shadows behind the obstacles stay unknown
}

}  // namespace
}  // namespace tensegrone::world
