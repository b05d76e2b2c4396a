// The map world against the analytic world of the same boxes, and against brute force over every
// cell on small random grids.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/world/occupancy_map.hpp"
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
