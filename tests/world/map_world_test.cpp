// A World built from a map (docs/maps.md) answers like the analytic world it was made of: an octree
// whose occupied cells are exactly three grid-aligned boxes, against the World of those boxes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "tensegrone/core/random.hpp"
#include "tensegrone/world/map_surfaces.hpp"
#include "tensegrone/world/occupancy_map.hpp"
#include "tensegrone/world/world.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

constexpr double kRes = 0.125;  // cell boundaries exact in binary

WorldSpec boxes() {
  WorldSpec spec;
  spec.bounds = Aabb{Vec3(0, 0, 0), Vec3(8, 8, 4)};
  spec.obstacles.push_back(testing::makeBox({2, 2, 0.5}, {1, 1.5, 1}, 0, true));     // a top
  spec.obstacles.push_back(testing::makeBox({5.5, 5, 1.25}, {2, 2, 2.5}, 0, true));  // a top
  spec.obstacles.push_back(testing::makeBox({6, 1.5, 2.5}, {1, 1, 0.5}, 0, true));   // in the air
  return spec;
}

/// The boxes as a fully known octree: every cell free but the boxes' and the ground layer's.
WorldSpec mapOf(const WorldSpec& truth) {
  auto data = std::make_shared<MapData>();
  data->format = MapFormat::kOctomapBinary;
  data->file = "boxes.bt";
  data->resolution = kRes;
  const World w(truth);
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i) {
        const Vec3 c = kRes * Vec3(i + 0.5, j + 0.5, k + 0.5);
        const bool occupied = k == 0 || w.signedDistance(c) < 0.0;
        data->cells.push_back({c, kRes, occupied ? 0.97 : 0.12});
      }
  WorldSpec spec;
  spec.bounds = truth.bounds;
  MapSpec m;
  m.file = "boxes.bt";
  m.data = data;
  spec.map = m;
  return spec;
}

struct MapWorld : ::testing::Test {
  WorldSpec truth_spec = boxes();
  World truth{truth_spec};
  World map{mapOf(truth_spec)};
};

TEST_F(MapWorld, DistancesAndSegmentsAreTheBoxes) {
  ASSERT_NE(map.map(), nullptr);
  EXPECT_TRUE(map.shapes().empty());
  Rng rng(5);
  int outside = 0;
  for (int t = 0; t < 2000; ++t) {
    const Vec3 p(rng.uniform(-1, 9), rng.uniform(-1, 9), rng.uniform(0, 4));
    const double d = truth.signedDistance(p);
    if (d > 0.0) {
      ++outside;
      EXPECT_NEAR(map.signedDistance(p), d, 1e-9) << p.transpose();
      EXPECT_NEAR(map.signedDistanceUpTo(p, 10.0), d, 1e-9);
      if (d > 0.3) {
        EXPECT_GE(map.signedDistanceUpTo(p, 0.3), 0.3);
      }
    } else {
      EXPECT_LE(map.signedDistance(p), 0.0) << p.transpose();
    }
    const Vec3 q = p + Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1));
    const double c = rng.uniform(0, 0.5);
    EXPECT_EQ(map.segmentClear(p, q, c), truth.segmentClear(p, q, c)) << p.transpose();
  }
  EXPECT_GT(outside, 1000);
}

TEST_F(MapWorld, NearbyTopStandingAndOccupiedAreTheBoxes) {
  Rng rng(6);
  Nearby near;
  for (int t = 0; t < 300; ++t) {
    const Vec3 p(rng.uniform(0, 8), rng.uniform(0, 8), rng.uniform(0.1, 4));
    const Aabb box{p.array() - 1.0, p.array() + 1.0};
    map.nearby(box, kAir, &near);
    const double d = truth.signedDistance(p);
    if (d > 0.0 && d < 1.0) {
      EXPECT_NEAR(near.distance(p), d, 1e-9) << p.transpose();
    }
    for (std::size_t i = 0; i < near.shapes().size(); ++i)
      EXPECT_NE(near.name(i).find("map cell"), std::string::npos);
    const Aabb column{Vec3(p.x() - 0.3, p.y() - 0.3, 0), Vec3(p.x() + 0.3, p.y() + 0.3, 4)};
    EXPECT_EQ(map.topIn(column), truth.topIn(column)) << p.transpose();
  }
  // What stands on the ground at least 0.5 m high: boxes 0 and 1 (box 2 is in the air).
  const std::vector<Footprint> want = truth.standingFootprints(0.5);
  const std::vector<Footprint> got = map.standingFootprints(0.5);
  ASSERT_EQ(want.size(), 2u);
  ASSERT_FALSE(got.empty());
  for (int t = 0; t < 500; ++t) {
    const Vec2 xy(rng.uniform(0, 8), rng.uniform(0, 8));
    double a = std::numeric_limits<double>::infinity(), b = a;
    for (const Footprint& f : want) a = std::min(a, f.signedDistance(xy));
    for (const Footprint& f : got) b = std::min(b, f.signedDistance(xy));
    if (a > 0.0) {
      EXPECT_NEAR(b, a, 1e-9) << xy.transpose();
    } else {
      EXPECT_LE(b, 0.0) << xy.transpose();
    }
  }
  EXPECT_TRUE(map.standingFootprints(2.6).empty());  // box 1 reaches 2.5 m
  const VoxelGrid grid{Vec3(0.01, 0.03, 0.02), 0.2, Eigen::Vector3i(39, 39, 19)};
  std::vector<std::uint8_t> a(grid.size(), 0), b(grid.size(), 0);
  ASSERT_TRUE(truth.markOccupied(grid, a, Termination()));
  ASSERT_TRUE(map.markOccupied(grid, b, Termination()));
  EXPECT_EQ(a, b);
}

TEST_F(MapWorld, SurfacesAreFoundLabeledAndNamedByPosition) {
  // The ground and three tops, labeled in grid order (z, then y, then x); from an octree the
  // heights are the top cells' centres.
  ASSERT_EQ(map.surfaces().size(), 4u);
  EXPECT_EQ(map.surfaces()[0].id, kGround);
  const SurfaceId a = kMapSurfaceBase + 0, b = kMapSurfaceBase + 1, c = kMapSurfaceBase + 2;
  EXPECT_EQ(map.surfaces()[1].id, a);
  EXPECT_DOUBLE_EQ(map.surfaceHeight(a), 1.0 - kRes / 2);
  EXPECT_DOUBLE_EQ(map.surfaceHeight(b), 2.5 - kRes / 2);
  EXPECT_DOUBLE_EQ(map.surfaceHeight(c), 2.75 - kRes / 2);
  ASSERT_NE(map.surface(b), nullptr);
  EXPECT_NEAR(map.surface(b)->area, 4.0, 1e-9);
  EXPECT_EQ(map.surface(kMapSurfaceBase + 3), nullptr);
  EXPECT_EQ(map.surfaceAt(Vec3(2, 2, 1.0 - kRes / 2)), a);
  EXPECT_EQ(map.surfaceAt(Vec3(5.5, 5, 2.5 - kRes / 2)), b);
  EXPECT_EQ(map.surfaceAt(Vec3(2, 2, 1.2)), kAir);
  EXPECT_EQ(map.surfaceAt(Vec3(0.5, 0.5, 0)), kGround);
  // Support and footprints: the analytic world's verdicts, disks away from the edges by a margin.
  Rng rng(8);
  int on_top = 0;
  for (int t = 0; t < 3000; ++t) {
    const Vec2 xy(rng.uniform(0, 8), rng.uniform(0, 8));
    const double r = rng.uniform(0.05, 0.8);
    for (const auto& [mid, tid] :
         {std::pair<SurfaceId, SurfaceId>{kGround, kGround}, {a, 0}, {b, 1}, {c, 2}}) {
      EXPECT_EQ(map.onSurface(mid, xy), truth.onSurface(tid, xy)) << xy.transpose() << " " << mid;
      const bool want = truth.diskOnSurface(tid, xy, r);
      if (want != truth.diskOnSurface(tid, xy, r + 1e-6)) continue;  // on the edge
      EXPECT_EQ(map.diskOnSurface(mid, xy, r), want) << xy.transpose() << " r " << r << " " << mid;
      on_top += want && mid != kGround;
    }
  }
  EXPECT_GT(on_top, 20);
}

TEST_F(MapWorld, ABodyOnAMapTopIgnoresTheCellsUnderItsPlane) {
  const SurfaceId a = kMapSurfaceBase + 0;
  const Vec3 contact(2, 2, map.surfaceHeight(a) + 0.01);  // inside the top cell, above the height
  EXPECT_LT(map.signedDistance(contact), 0.0);
  // Box 1 is the nearest then, 3.2 m off: its cells above the plane still count.
  EXPECT_NEAR(map.signedDistance(contact, a), truth.signedDistance(contact, 0), 0.1);
  EXPECT_GT(map.signedDistance(contact, a), 3.0);
  EXPECT_TRUE(map.segmentClear(contact, contact + Vec3(0.4, 0, 0.3), 0.05, a));
  EXPECT_FALSE(map.segmentClear(contact, contact + Vec3(0.4, 0, 0.3), 0.05));
  Nearby near;
  map.nearby(Aabb{contact.array() - 0.5, contact.array() + 0.5}, a, &near);
  EXPECT_TRUE(near.shapes().empty());
  // Ignoring the ground does not lift the floor; a higher top's plane lies over box 0 too.
  EXPECT_LT(map.signedDistance(contact, kGround), 0.0);
  EXPECT_GT(map.signedDistance(contact, kMapSurfaceBase + 1), 0.0);
}

TEST(MapWorldGround, HolesUpToFourColumnsAreClosedWiderOnesAreNot) {
  // The ground layer without returns in a 3 x 3 patch round (2, 2) and a 5 x 5 one round (6, 6).
  WorldSpec spec = mapOf(WorldSpec{Aabb{Vec3(0, 0, 0), Vec3(8, 8, 4)}, true, {}, {}});
  auto data = std::make_shared<MapData>(*spec.map->data);
  const auto hole = [](const Vec3& c, double x, double y, int half) {
    return std::abs(c.x() - x) < (half + 0.5) * kRes && std::abs(c.y() - y) < (half + 0.5) * kRes;
  };
  for (MapCell& cell : data->cells) {
    if (cell.center.z() > kRes) continue;
    if (hole(cell.center, 2.0625, 2.0625, 1) || hole(cell.center, 6.0625, 6.0625, 2))
      cell.occupancy = 0.12;
  }
  spec.map->data = data;
  const World w(spec);
  EXPECT_TRUE(w.onSurface(kGround, {2.06, 2.06}));              // closed
  EXPECT_FALSE(w.onSurface(kGround, {6.06, 6.06}));             // too wide: its centre stays open
  EXPECT_FALSE(w.onSurface(kGround, {6.06 + 2 * kRes, 6.06}));  // nor is its rim: no shrinking
  EXPECT_TRUE(w.diskOnSurface(kGround, {2.06, 2.06}, 0.4));
  EXPECT_FALSE(w.diskOnSurface(kGround, {6.06, 6.06}, 0.4));
}

// A cloud of a box whose top (0.55 m) lies inside a cell (0.5-0.6 m): the World's queries end the
// top's cells at the height of its points, as the analytic box ends, not at the cell's upper face.
TEST(MapWorldTops, ATopsCellsEndAtTheHeightOfItsPoints) {
  auto data = std::make_shared<MapData>();
  data->format = MapFormat::kXyz;
  data->file = "box.xyz";
  const double top = 0.55;
  for (double x = 0.01; x < 4.0; x += 0.05)
    for (double y = 0.01; y < 4.0; y += 0.05) data->points.push_back(Vec3(x, y, 0.0));
  for (double x = 1.51; x < 2.5; x += 0.02)  // the top, inside cells 1.5-2.5 in x and y
    for (double y = 1.51; y < 2.5; y += 0.02) data->points.push_back(Vec3(x, y, top));
  WorldSpec spec;
  spec.bounds = Aabb{Vec3(0, 0, 0), Vec3(4, 4, 2)};
  MapSpec m;
  m.file = "box.xyz";
  m.resolution_m = 0.1;
  m.unknown_free = true;
  m.data = data;
  spec.map = m;
  const World w(spec);
  ASSERT_EQ(w.mapSurfaces().size(), 2u);
  const SurfaceId id = kMapSurfaceBase + 0;
  ASSERT_NEAR(w.surfaceHeight(id), top, 1e-9);
  // The analytic slab of the top: its upper face at `top` over [1.5, 2.5]^2.
  const Vec3 c(2.0, 2.0, 0.0);
  for (double d : {0.0, 0.01, 0.049, 0.05, 0.2, 0.4}) {
    const Vec3 p = c + Vec3(0.1, -0.2, top + d);
    EXPECT_NEAR(w.signedDistance(p), d, 1e-6) << d;
    EXPECT_NEAR(w.signedDistanceUpTo(p, 1.0), d, 1e-6) << d;
  }
  EXPECT_LT(w.signedDistance(c + Vec3(0, 0, top - 0.01)), 0.0);  // under the height: inside
  // Across the top 0.2 m above it: clear by 0.19, not by 0.21 (by 0.15 before the cap).
  const Vec3 a(1.0, 2.0, top + 0.2), b(3.0, 2.0, top + 0.2);
  EXPECT_TRUE(w.segmentClear(a, b, 0.19));
  EXPECT_FALSE(w.segmentClear(a, b, 0.21));
  EXPECT_NEAR(w.topIn(Aabb{Vec3(1.8, 1.8, 0), Vec3(2.2, 2.2, 2)}), top, 1e-6);
  Nearby near;
  w.nearby(Aabb{Vec3(1.8, 1.8, 0.3), Vec3(2.2, 2.2, 1)}, kAir, &near);
  ASSERT_FALSE(near.shapes().empty());
  double highest = 0.0;
  for (const PreparedObstacle* o : near.shapes())
    highest = std::max(highest, o->obstacle().center.z() + 0.5 * o->obstacle().size.z());
  EXPECT_NEAR(highest, top, 1e-6);
  // Occupied voxels: centres under the height only.
  VoxelGrid grid{Vec3(1.9, 1.9, 0.5), 0.025, Eigen::Vector3i(2, 2, 4)};
  std::vector<std::uint8_t> occ(grid.size(), 0);
  ASSERT_TRUE(w.markOccupied(grid, occ, Termination()));
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(occ[grid.index({0, 0, k})] != 0, grid.centerOf({0, 0, k}).z() < top) << k;
}

}  // namespace
}  // namespace tensegrone::world
