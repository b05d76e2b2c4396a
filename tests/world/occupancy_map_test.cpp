// The map world against the analytic world of the same boxes, and against brute force over every
// cell on small random grids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/world/occupancy_map.hpp"
#include "tensegrone/world/scanner.hpp"
#include "tensegrone/world/world.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

using testing::makeBox;

// An octree's worth of cells at `res` over `bounds`: occupied where the cell's centre lies in an
// obstacle, free elsewhere (every cell known).
MapData cellsOf(const World& w, double res) {
  MapData m;
  m.format = MapFormat::kOctomapBinary;
  m.file = "boxes.bt";
  m.resolution = res;
  const Aabb& b = w.bounds();
  for (double z = b.min.z() + res / 2; z < b.max.z(); z += res)
    for (double y = b.min.y() + res / 2; y < b.max.y(); y += res)
      for (double x = b.min.x() + res / 2; x < b.max.x(); x += res)
        m.cells.push_back({Vec3(x, y, z), res, w.signedDistance(Vec3(x, y, z)) < 0 ? 0.97 : 0.12});
  return m;
}

// Separate boxes on cell boundaries (0.25 m cells), one standing on the ground, one in the air.
World alignedBoxes() {
  WorldSpec s;
  s.bounds = Aabb{Vec3(0, 0, 0), Vec3(6, 5, 3)};
  s.obstacles = {makeBox(Vec3(1.5, 1.5, 0.75), Vec3(1.0, 1.5, 1.5)),
                 makeBox(Vec3(4.0, 3.0, 2.0), Vec3(1.5, 1.0, 0.5)),
                 makeBox(Vec3(4.25, 1.0, 0.5), Vec3(0.5, 0.5, 1.0))};
  return World(s);
}

TEST(OccupancyMap, DistancesEqualTheAnalyticBoxesOnCellBoundaries) {
  World w = alignedBoxes();
  OccupancyMap m = OccupancyMap::fromData(cellsOf(w, 0.25), w.bounds(), MapSettings{});
  Rng rng(7);
  for (int n = 0; n < 2000; ++n) {
    Vec3 p(rng.uniform(-0.5, 6.5), rng.uniform(-0.5, 5.5), rng.uniform(0.0, 3.5));
    EXPECT_NEAR(m.signedDistance(p), w.signedDistance(p), 1e-9) << p.transpose();
    double cap = 0.4;
    double d = m.signedDistance(p, cap);
    if (w.signedDistance(p) < cap) {
      EXPECT_NEAR(d, w.signedDistance(p), 1e-9);
    } else {
      EXPECT_GE(d, cap);
    }
  }
}

TEST(OccupancyMap, SegmentTestsAgreeWithTheAnalyticWorld) {
  World w = alignedBoxes();
  OccupancyMap m = OccupancyMap::fromData(cellsOf(w, 0.25), w.bounds(), MapSettings{});
  Rng rng(11);
  int clear = 0, blocked = 0;
  for (int n = 0; n < 3000; ++n) {
    Vec3 a(rng.uniform(0, 6), rng.uniform(0, 5), rng.uniform(0, 3));
    Vec3 b = a + Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-1, 1));
    double c = rng.uniform(0.0, 0.5);
    bool truth = w.segmentClear(a, b, c);
    EXPECT_EQ(m.segmentClear(a, b, c), truth)
        << a.transpose() << " -> " << b.transpose() << " c " << c;
    (truth ? clear : blocked) += 1;
  }
  EXPECT_GT(clear, 300);  // both answers are exercised
  EXPECT_GT(blocked, 300);
}

TEST(OccupancyMap, RandomGridsAgreeWithBruteForceOverEveryCell) {
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const double res = 0.3;
    MapData d;
    d.format = MapFormat::kOctomapFull;
    d.file = "random.ot";
    d.resolution = res;
    Aabb bounds{Vec3(-0.6, 0.3, 0.0), Vec3(2.4, 3.0, 1.8)};
    for (double z = res / 2; z < 1.8; z += res)
      for (double y = 0.3 + res / 2; y < 3.0; y += res)
        for (double x = -0.6 + res / 2; x < 2.4; x += res) {
          double u = rng.uniform01();
          if (u < 0.8)
            d.cells.push_back({Vec3(x, y, z), res, u < 0.15 ? 0.9 : 0.3});  // else unknown
        }
    MapSettings s;
    s.unknown_is_free = trial % 2 == 0;
    OccupancyMap m = OccupancyMap::fromData(d, bounds, s);
    // The brute-force oracle: every cell's box, the ground layer's rule applied by hand.
    std::vector<Aabb> in, out;
    Eigen::Vector3i n = m.dims();
    for (int k = -1; k <= n.z(); ++k)
      for (int j = -1; j <= n.y(); ++j)
        for (int i = -1; i <= n.x(); ++i) {
          bool inside = i >= 0 && j >= 0 && k >= 0 && i < n.x() && j < n.y() && k < n.z();
          auto obstacle = [&](int kk) {
            CellState st = m.state(i, j, kk);
            return st == CellState::kOccupied || (st == CellState::kUnknown && !s.unknown_is_free);
          };
          bool b = inside && (k == 0 ? obstacle(1) : obstacle(k));
          EXPECT_EQ(m.blocked(i, j, k), b);
          (b ? in : out).push_back(m.cellBox(i, j, k));
        }
    auto dist = [](const std::vector<Aabb>& boxes, const Vec3& p) {
      double best = std::numeric_limits<double>::infinity();
      for (const Aabb& b : boxes)
        best = std::min(best, (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0).norm());
      return best;
    };
    for (int q = 0; q < 200; ++q) {
      Vec3 p(rng.uniform(-1.0, 2.8), rng.uniform(0.0, 3.4), rng.uniform(0.0, 2.2));
      Eigen::Vector3i c = m.cellOf(p);
      double truth = m.blocked(c.x(), c.y(), c.z()) ? -dist(out, p) : dist(in, p);
      EXPECT_NEAR(m.signedDistance(p), truth, 1e-12) << "trial " << trial << " p " << p.transpose();
    }
  }
}

TEST(OccupancyMap, UnknownSpaceIsAnObstacleUnlessTheAirPolicySaysFree) {
  MapData d;
  d.format = MapFormat::kXyz;
  d.file = "two.xyz";
  d.points = {Vec3(1.05, 1.05, 1.05), Vec3(50, 50, 50)};
  Aabb bounds{Vec3(0, 0, 0), Vec3(2, 2, 2)};
  MapSettings s;
  s.resolution_m = 0.1;
  OccupancyMap closed = OccupancyMap::fromData(d, bounds, s);
  EXPECT_EQ(closed.blockedCells(), 20u * 20u * 20u);  // no origin: nothing is known free
  s.unknown_is_free = true;
  OccupancyMap open = OccupancyMap::fromData(d, bounds, s);
  EXPECT_EQ(open.blockedCells(), 1u);
  EXPECT_NEAR(open.signedDistance(Vec3(1.5, 1.05, 1.05)), 0.4, 1e-9);
  EXPECT_NEAR(open.signedDistance(Vec3(1.05, 1.05, 1.08)), -0.02, 1e-9);
  EXPECT_FALSE(open.segmentClear(Vec3(0.5, 1.05, 1.05), Vec3(1.5, 1.05, 1.05), 0.0));
  EXPECT_TRUE(open.segmentClear(Vec3(0.5, 1.05, 1.5), Vec3(1.5, 1.05, 1.5), 0.3));
  EXPECT_FALSE(open.segmentClear(Vec3(0.5, 1.05, 1.5), Vec3(1.5, 1.05, 1.5), 0.41));
}

// The seen volume (docs/maps.md, Unknown space): a spinning scan (1 deg) of posts and a box
// from 1.5 m. The oracle is the analytic world: a cell is visible when the segment from the sensor
// to its far side meets something two cells beyond the cell and passes a cell clear of the
// obstacles. 8-13 m from the sensor OctoMap's rays alone leave much of the air just above the
// ground unknown; with the seen volume almost all of it is free, and the obstacles reach out of the
// blocked cells by less than the clearance growth.
TEST(OccupancyMap, TheSeenVolumeIsFreeBetweenTheRaysAndNeverInAnObstacle) {
  WorldSpec spec;
  spec.bounds = Aabb{Vec3(0, 0, 0), Vec3(28, 28, 3)};
  spec.obstacles = {testing::makeCylinder(Vec2(17, 14), 0.4, 0, 3),
                    testing::makeCylinder(Vec2(11, 17), 0.6, 0, 3),
                    makeBox(Vec3(12, 10, 0.5), Vec3(2, 1, 1), 25.0)};
  const World w(spec);
  ScanSettings st;
  st.viewpoints = {Vec3(14, 14, 1.5)};
  st.step_deg = 1.0;
  st.max_elevation_deg = 20.0;
  st.max_range_m = 16.0;
  const Scan scan = simulateScan(w, st);
  MapData d;
  d.format = MapFormat::kPcd;
  d.file = "scan.pcd";
  d.points = scan.points;
  MapSettings ms;
  ms.resolution_m = 0.1;
  ms.sensor_origins = st.viewpoints;
  ms.max_range_m = st.max_range_m;
  ms.sensor_step_deg = st.step_deg;
  const OccupancyMap seen = OccupancyMap::fromData(d, w.bounds(), ms, scan.viewpoint);
  ms.sensor_step_deg = 10.0;  // bins far wider than the rays' spacing: only OctoMap's own rays
  const OccupancyMap rays = OccupancyMap::fromData(d, w.bounds(), ms, scan.viewpoint);
  const Vec3 o = st.viewpoints[0];
  const double res = 0.1, pi = std::acos(-1.0);
  int visible = 0, free_seen = 0, free_rays = 0;
  for (int k = 1; k <= 6; ++k)  // the air a resting body fills, 0.1-0.7 m
    for (int j = 0; j < seen.dims().y(); ++j)
      for (int i = 0; i < seen.dims().x(); ++i) {
        const Aabb box = seen.cellBox(i, j, k);
        const Vec3 c = 0.5 * (box.min + box.max);
        const double r = (c - o).norm();
        if (r < 8.0 || r > 13.0) continue;
        // Visible: the ray through the cell's centre hits something (an obstacle, or the ground
        // inside the bounds) two cells beyond it, and passes a cell clear of every obstacle.
        const Vec3 dir = (c - o) / r;
        if (std::asin(dir.z()) > (st.max_elevation_deg - 1.0) * pi / 180.0) continue;
        double hit = castRay(w, o, dir, st.max_range_m);
        if (dir.z() < 0.0) {
          const double t = -o.z() / dir.z();
          const Vec3 g = o + t * dir;
          if (w.bounds().contains(Vec3(g.x(), g.y(), 0.0)) && (hit < 0.0 || t < hit)) hit = t;
        }
        if (hit < r + 2.0 * res || !w.segmentClear(o, o + (r + res) * dir, res)) continue;
        ++visible;
        free_seen += seen.state(i, j, k) == CellState::kFree ? 1 : 0;
        free_rays += rays.state(i, j, k) == CellState::kFree ? 1 : 0;
      }
  ASSERT_GT(visible, 10000);
  // The obstacles reach out of the blocked cells by less than the clearance growth R / 2 + 3 sigma
  // (docs/maps.md, Clearance): every point inside an obstacle lies within it of a blocked cell.
  Rng rng(3);
  double reach_out = 0.0;
  for (int n = 0; n < 200000; ++n) {
    const Vec3 p(rng.uniform(9, 19), rng.uniform(7, 19), rng.uniform(0.1, 2.9));
    if (w.signedDistance(p) >= 0.0) continue;
    reach_out = std::max(reach_out, seen.signedDistance(p, 1.0));
  }
  EXPECT_LT(reach_out, mapClearanceGrowth(res, st.range_noise_m));

  EXPECT_GT(free_seen, 0.98 * visible) << free_seen << " of " << visible;
  EXPECT_LT(free_rays, 0.8 * visible) << free_rays << " of " << visible;
  // The posts' shadows stay unknown: no ray went behind them.
  const Eigen::Vector3i behind = seen.cellOf(Vec3(18.5, 14.0, 0.3));
  EXPECT_EQ(seen.state(behind.x(), behind.y(), behind.z()), CellState::kUnknown);
  // The sky: rays up that left the bounds returned nothing. Unknown by default; with `no_return:
  // free` and the field of view stated, free in the view, still unknown above it and in shadows.
  const auto stateAt = [](const OccupancyMap& m, const Vec3& p) {
    const Eigen::Vector3i c = m.cellOf(p);
    return m.state(c.x(), c.y(), c.z());
  };
  const Vec3 sky(14.05, 19.05, 2.55), above(14.05, 15.05, 2.85);  // 11 and 54 deg up
  EXPECT_EQ(stateAt(seen, sky), CellState::kUnknown);
  EXPECT_EQ(stateAt(rays, sky), CellState::kUnknown);
  ms.sensor_step_deg = st.step_deg;
  ms.no_return_free = true;
  ms.max_elevation_deg = st.max_elevation_deg;
  const OccupancyMap open = OccupancyMap::fromData(d, w.bounds(), ms, scan.viewpoint);
  EXPECT_EQ(stateAt(open, sky), CellState::kFree);
  EXPECT_EQ(stateAt(open, above), CellState::kUnknown);
  EXPECT_EQ(stateAt(open, Vec3(18.5, 14.0, 0.3)), CellState::kUnknown);
  for (int k = 0; k < open.dims().z(); ++k)
    for (int j = 0; j < open.dims().y(); ++j)
      for (int i = 0; i < open.dims().x(); ++i) {
        if (open.state(i, j, k) != CellState::kFree || seen.state(i, j, k) == CellState::kFree)
          continue;
        const Aabb box = open.cellBox(i, j, k);  // freed by no_return: nothing of an obstacle
        EXPECT_GT(w.signedDistance(0.5 * (box.min + box.max)), 0.5 * res)
            << i << " " << j << " " << k;
      }
}

TEST(OccupancyMap, BadMapsAreInputErrorsNamingTheFile) {
  MapData d;
  d.format = MapFormat::kPly;
  d.file = "far.ply";
  d.points = {Vec3(50, 50, 50)};
  Aabb bounds{Vec3(0, 0, 0), Vec3(2, 2, 2)};
  try {
    OccupancyMap::fromData(d, bounds, MapSettings{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "far.ply: world.map: no point of the cloud lies inside the world's bounds");
  }
  MapData t;
  t.format = MapFormat::kOctomapBinary;
  t.file = "coarse.bt";
  t.resolution = 0.2;
  t.cells = {{Vec3(1.1, 1.1, 1.1), 0.2, 0.9}};
  MapSettings s;
  s.resolution_m = 0.1;
  EXPECT_THROW(OccupancyMap::fromData(t, bounds, s), InputError);
  s.resolution_m = 0.0;  // take the file's
  EXPECT_EQ(OccupancyMap::fromData(t, bounds, s).resolution(), 0.2);
  t.cells[0].center = Vec3(9, 9, 9);
  EXPECT_THROW(OccupancyMap::fromData(t, bounds, s), InputError);
}

}  // namespace
}  // namespace tensegrone::world
