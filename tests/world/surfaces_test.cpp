// Rollable surfaces: components, areas and support queries.
//
//   y
//   4 |  +---------+ 3 (top 2, 1 mm above box 1)      5: prism over 3 and beyond (top 2)
//     |  |    3    |
//   2 +--+----+----+---------+
//     | 0    | 1  |    2     |   0, 1: top 2, touching at x = 2;  2: top 3, touching 1 but higher
//   0 +------+----+----------+--- x
//     0      2    4          6
#include <gtest/gtest.h>

#include <cmath>

#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

using testing::makeBox;
using testing::makeCylinder;
using testing::makePrism;
using testing::makeSphere;

WorldSpec blocks() {
  WorldSpec spec;
  spec.bounds.max = Vec3(20, 20, 8);
  spec.obstacles.push_back(makeBox({1, 1, 1}, {2, 2, 2}, 0, true));      // 0
  spec.obstacles.push_back(makeBox({3, 1, 1}, {2, 2, 2}, 0, true));      // 1 touches 0
  spec.obstacles.push_back(makeBox({5, 1, 1.5}, {2, 2, 3}, 0, true));    // 2 higher
  spec.obstacles.push_back(makeBox({3, 3.001, 1}, {2, 2, 2}, 0, true));  // 3: 1 mm gap to 1
  spec.obstacles.push_back(
      makePrism({{3.5, 3.5}, {6, 3.5}, {6, 6}, {5, 4.5}, {3.5, 6}}, 0, 2, true));
  spec.obstacles.push_back(makeBox({10, 10, 5}, {2, 2, 1}, 0, true));  // 5: floating
  spec.obstacles.push_back(makeSphere({15, 15, 1}, 1));                // 6: on the ground
  spec.obstacles.push_back(makeBox({1, 8, 1}, {2, 2, 2}, 0, false));   // 7: not rollable
  spec.obstacles.push_back(makeBox({3, 8, 1}, {2, 2, 2}, 0, true));    // 8: touches 7 only
  return spec;
}

TEST(Surfaces, TouchingTopsMergeAndGapsOrHeightsSplit) {
  const World w(blocks());
  EXPECT_EQ(w.surfaceOfObstacle(0), 0);
  EXPECT_EQ(w.surfaceOfObstacle(1), 0);     // touching, same height
  EXPECT_EQ(w.surfaceOfObstacle(2), 2);     // touching, but 1 m higher
  EXPECT_EQ(w.surfaceOfObstacle(3), 3);     // 1 mm gap
  EXPECT_EQ(w.surfaceOfObstacle(4), 3);     // the prism overlaps 3
  EXPECT_EQ(w.surfaceOfObstacle(6), kAir);  // a sphere has no top
  EXPECT_EQ(w.surfaceOfObstacle(7), kAir);
  EXPECT_EQ(w.surfaceOfObstacle(8), 8);
  std::vector<SurfaceId> ids;
  for (const Surface& s : w.surfaces()) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<SurfaceId>{kGround, 0, 2, 3, 5, 8}));
  const Surface* s0 = w.surface(0);
  ASSERT_NE(s0, nullptr);
  EXPECT_EQ(s0->obstacles, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(s0->height, 2.0);
  EXPECT_DOUBLE_EQ(s0->area, 8.0);
  EXPECT_EQ(s0->box.min, Vec3(0, 0, 2));
  EXPECT_EQ(s0->box.max, Vec3(4, 2, 2));
  EXPECT_EQ(w.surface(1), s0);  // any obstacle of a component names it
  EXPECT_EQ(w.surface(6), nullptr);
  EXPECT_EQ(w.surface(7), nullptr);
  EXPECT_EQ(w.surface(99), nullptr);
}

TEST(Surfaces, SurfaceHeightIsTheTopOrTheGround) {
  WorldSpec spec = blocks();
  spec.bounds.min.z() = -0.5;
  const World w(spec);
  // Tops from the boxes' centre + half size; any obstacle of a component names it.
  EXPECT_DOUBLE_EQ(w.surfaceHeight(0), 2.0);
  EXPECT_DOUBLE_EQ(w.surfaceHeight(1), 2.0);
  EXPECT_DOUBLE_EQ(w.surfaceHeight(2), 3.0);
  EXPECT_DOUBLE_EQ(w.surfaceHeight(4), 2.0);
  EXPECT_DOUBLE_EQ(w.surfaceHeight(5), 5.5);
  // The ground, and what names no rollable surface, give the bounds' floor.
  for (SurfaceId id : {kGround, kAir, 6, 7, 99}) EXPECT_DOUBLE_EQ(w.surfaceHeight(id), -0.5) << id;
  spec.ground_rollable = false;
  EXPECT_DOUBLE_EQ(World(spec).surfaceHeight(kGround), -0.5);
}

TEST(Surfaces, TinyHeightDifferenceStillMerges) {
  WorldSpec spec;
  spec.bounds.max = Vec3(10, 10, 5);
  spec.obstacles.push_back(makeBox({1, 1, 1}, {2, 2, 2}, 0, true));
  spec.obstacles.push_back(makeCylinder({3, 1}, 1, 0, 2 + 5e-7, true));  // within 1e-6, overlapping
  spec.obstacles.push_back(makeBox({5, 1, 1}, {2, 2, 2 + 4e-6}, 0, true));  // beyond 1e-6
  const World w(spec);
  EXPECT_EQ(w.surfaceOfObstacle(1), 0);
  EXPECT_EQ(w.surfaceOfObstacle(2), 2);
}

/// Area of a union of footprints by counting a fine grid of cell centres (independent oracle).
double gridArea(const std::vector<Obstacle>& obs, const std::vector<int>& which, const Aabb& box,
                int n) {
  const Vec3 size = box.max - box.min;
  int inside = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 q = box.min.head<2>() + Vec2((i + 0.5) * size.x() / n, (j + 0.5) * size.y() / n);
      for (int k : which)
        if (footprintSignedDistance(obs[k], q) < 0) {
          ++inside;
          break;
        }
    }
  return inside * size.x() * size.y() / (static_cast<double>(n) * n);
}

TEST(Surfaces, UnionAreasMatchAGridCount) {
  const WorldSpec spec = blocks();
  const World w(spec);
  const Surface* s3 = w.surface(3);
  ASSERT_NE(s3, nullptr);
  EXPECT_NEAR(s3->area, gridArea(spec.obstacles, s3->obstacles, s3->box, 800), 2e-3 * s3->area);
  // Overlapping yawed boxes, cylinders and a non-convex prism at one height.
  Rng rng(4);
  WorldSpec r;
  r.bounds.max = Vec3(10, 10, 5);
  for (int k = 0; k < 6; ++k) {
    const Vec2 c(rng.uniform(3, 6), rng.uniform(3, 6));
    if (k % 3 == 0)
      r.obstacles.push_back(makeBox({c.x(), c.y(), 1}, {2, 1, 2}, rng.uniform(0, 90), true));
    if (k % 3 == 1) r.obstacles.push_back(makeCylinder(c, 0.8, 0, 2, true));
    if (k % 3 == 2)
      r.obstacles.push_back(makePrism(testing::lShape(c - Vec2(1, 1), true), 0, 2, true));
  }
  const World wr(r);
  const Surface* s = wr.surface(0);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->obstacles.size(), 6u);
  EXPECT_NEAR(s->area, gridArea(r.obstacles, s->obstacles, s->box, 800), 2e-3 * s->area);
}

TEST(Surfaces, GroundAreaExcludesWhatStandsOnIt) {
  const WorldSpec spec = blocks();
  const World w(spec);
  const Surface* g = w.surface(kGround);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g, &w.surfaces().front());
  // Standing: 0, 1, 2, 3, 7, 8 (2 x 2 each) and the prism (4.375, overlapping 3 by 0.5 x 0.501).
  // The floating box 5 and the sphere 6 take no ground.
  const double prism = footprintArea(spec.obstacles[4]);
  EXPECT_NEAR(prism, 2.5 * 2.5 - 0.5 * 2.5 * 1.5, 1e-12);
  const double standing = 6 * 4.0 + prism - 0.5 * 0.501;
  EXPECT_NEAR(g->area, 400.0 - standing, 1e-6);
  EXPECT_DOUBLE_EQ(g->height, 0.0);
  WorldSpec none = spec;
  none.ground_rollable = false;
  const World wn(none);
  EXPECT_EQ(wn.surface(kGround), nullptr);
  EXPECT_EQ(wn.surfaces().front().id, 0);
  EXPECT_FALSE(wn.onSurface(kGround, {10, 2}));
}

TEST(Surfaces, OnSurfaceAndDisks) {
  const World w(blocks());
  EXPECT_TRUE(w.onSurface(0, {1, 1}));
  EXPECT_TRUE(w.onSurface(0, {2, 1}));        // the shared edge
  EXPECT_TRUE(w.onSurface(0, {4, 2}));        // a corner: boundary included
  EXPECT_FALSE(w.onSurface(0, {3, 2.0005}));  // in the 1 mm gap
  EXPECT_FALSE(w.onSurface(3, {3, 2.0005}));
  EXPECT_TRUE(w.onSurface(3, {5.9, 5.5}));   // on the prism
  EXPECT_FALSE(w.onSurface(3, {5.5, 5.5}));  // in the prism's notch
  EXPECT_FALSE(w.onSurface(2, {1, 1}));
  EXPECT_FALSE(w.onSurface(6, {15, 15}));
  // Ground: not under what stands on it, but under the floating box and beside the sphere's
  // contact.
  EXPECT_FALSE(w.onSurface(kGround, {1, 1}));
  EXPECT_TRUE(w.onSurface(kGround, {2, 0}));  // on a standing footprint's edge: not inside it
  EXPECT_TRUE(w.onSurface(kGround, {10, 10}));
  EXPECT_TRUE(w.onSurface(kGround, {15, 15}));
  EXPECT_FALSE(w.onSurface(kGround, {-0.1, 5}));
  // Disks: wholly on one top, straddling the seam of two touching tops, over an edge, over the gap.
  EXPECT_TRUE(w.diskOnSurface(0, {1, 1}, 0.9));
  EXPECT_TRUE(w.diskOnSurface(0, {2, 1}, 0.9));
  EXPECT_FALSE(w.diskOnSurface(0, {2, 1}, 1.1));
  EXPECT_FALSE(w.diskOnSurface(0, {3, 1.8}, 0.3));
  EXPECT_TRUE(w.diskOnSurface(3, {3, 3.3}, 0.4));
  EXPECT_FALSE(w.diskOnSurface(3, {3, 2.2}, 0.3));  // over the 1 mm gap
  // Covered by box 3 and the prism together but by neither alone; larger, it leaves both.
  EXPECT_TRUE(w.diskOnSurface(3, {3.75, 3.75}, 0.3));
  EXPECT_FALSE(w.diskOnSurface(3, {3.75, 3.75}, 0.45));
  EXPECT_TRUE(w.diskOnSurface(kGround, {10, 5}, 2.0));
  EXPECT_FALSE(w.diskOnSurface(kGround, {10, 5}, 5.5));   // beyond the bounds
  EXPECT_FALSE(w.diskOnSurface(kGround, {6.4, 1}, 0.5));  // reaches under box 2
  EXPECT_TRUE(w.diskOnSurface(kGround, {6.6, 1}, 0.5));
}

/// True when every sample of the disk (a polar grid, ~1 cm apart) lies in some footprint.
bool sampledDiskInUnion(const std::vector<Obstacle>& obs, const Vec2& c, double r) {
  for (int ring = 0; ring <= 40; ++ring) {
    const double rr = r * ring / 40.0;
    const int n = std::max(1, static_cast<int>(2 * kPi * rr / 0.01));
    for (int i = 0; i < n; ++i) {
      const Vec2 q = c + rr * Vec2(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n));
      bool in = false;
      for (const Obstacle& o : obs) in = in || footprintSignedDistance(o, q) <= 0;
      if (!in) return false;
    }
  }
  return true;
}

TEST(Surfaces, DisksOnUnionsMatchDenseSampling) {
  Rng rng(21);
  int yes = 0, no = 0;
  for (int world = 0; world < 4; ++world) {
    WorldSpec spec;
    spec.bounds.max = Vec3(10, 10, 5);
    for (int k = 0; k < 5; ++k) {  // a chain of overlapping tops at one height
      const Vec2 c(3 + 0.9 * k, 5 + rng.uniform(-0.5, 0.5));
      if (k % 3 == 0)
        spec.obstacles.push_back(
            makeBox({c.x(), c.y(), 1}, {1.5, 1.2, 2}, rng.uniform(0, 90), true));
      if (k % 3 == 1) spec.obstacles.push_back(makeCylinder(c, 0.7, 0, 2, true));
      if (k % 3 == 2)
        spec.obstacles.push_back(
            makePrism(testing::lShape(c - Vec2(0.8, 0.8), k % 2 == 0), 0, 2, true));
    }
    const World w(spec);
    ASSERT_EQ(w.surface(0)->obstacles.size(), 5u);
    for (int t = 0; t < 60; ++t) {
      const Vec2 c(rng.uniform(2.5, 7.5), rng.uniform(4, 6));
      const double r = rng.uniform(0.05, 0.8);
      const bool got = w.diskOnSurface(0, c, r);
      if (sampledDiskInUnion(spec.obstacles, c, 1.05 * r)) {
        EXPECT_TRUE(got) << c.transpose() << " r " << r;
        ++yes;
      } else if (!sampledDiskInUnion(spec.obstacles, c, 0.95 * r)) {
        EXPECT_FALSE(got) << c.transpose() << " r " << r;
        ++no;
      }
    }
  }
  EXPECT_GT(yes, 10);
  EXPECT_GT(no, 10);
}

TEST(Surfaces, SurfaceAt) {
  const World w(blocks());
  EXPECT_EQ(w.surfaceAt({3, 1, 2}), 0);
  EXPECT_EQ(w.surfaceAt({5, 1, 3}), 2);
  EXPECT_EQ(w.surfaceAt({5, 1, 2}), kAir);  // inside box 2 at the height of surface 0
  EXPECT_EQ(w.surfaceAt({5.9, 5, 2}), 3);
  EXPECT_EQ(w.surfaceAt({5, 5, 2}), kAir);  // the notch
  EXPECT_EQ(w.surfaceAt({10, 5, 0}), kGround);
  EXPECT_EQ(w.surfaceAt({10, 5, 1e-7}), kGround);
  EXPECT_EQ(w.surfaceAt({10, 5, 1e-3}), kAir);
  EXPECT_EQ(w.surfaceAt({10, 5, 1e-3}, 1e-2), kGround);
  EXPECT_EQ(w.surfaceAt({1, 8, 2}), kAir);  // a top that is not rollable
  EXPECT_EQ(w.surfaceAt({10, 10, 5.5}), 5);
  EXPECT_EQ(w.surfaceAt({10, 10, 0}), kGround);  // under the floating box
}

}  // namespace
}  // namespace tensegrone::world
