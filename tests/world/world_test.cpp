// World queries against brute force over every obstacle.
#include "tensegrone/world/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tensegrone/world/shapes.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

double bruteDistance(const WorldSpec& spec, const Vec3& p, SurfaceId skip_root, const World& w,
                     int* nearest = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(spec.obstacles.size()); ++k) {
    if (skip_root != kAir && w.surfaceOfObstacle(k) == skip_root) continue;
    const double d = signedDistance(spec.obstacles[k], p).distance;
    if (d < best) {
      best = d;
      if (nearest) *nearest = k;
    }
  }
  return best;
}

TEST(World, SignedDistanceMatchesBruteForce) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const WorldSpec spec = testing::randomWorld(seed, 80, 30.0);
    const World w(spec);
    Rng rng(seed + 100);
    for (int t = 0; t < 300; ++t) {
      // Some points well outside the bounds too.
      const Vec3 p(rng.uniform(-10, 40), rng.uniform(-10, 40), rng.uniform(-2, 6));
      int nb = -1, nw = -2;
      const double b = bruteDistance(spec, p, kAir, w, &nb);
      EXPECT_DOUBLE_EQ(w.signedDistance(p, kAir, &nw), b) << p.transpose();
      EXPECT_DOUBLE_EQ(signedDistance(spec.obstacles[nw], p).distance, b);
      const double up = w.signedDistanceUpTo(p, 1.0);
      if (b < 1.0) {
        EXPECT_DOUBLE_EQ(up, b);
      } else {
        EXPECT_GE(up, 1.0);
      }
    }
  }
}

TEST(World, EmptyWorldIsInfinitelyFar) {
  WorldSpec spec;
  spec.bounds.max = Vec3(10, 10, 5);
  const World w(spec);
  int n = 7;
  EXPECT_TRUE(std::isinf(w.signedDistance({1, 1, 1}, kAir, &n)));
  EXPECT_EQ(n, -1);
  EXPECT_TRUE(w.segmentClear({0, 0, 1}, {10, 10, 1}, 0.5));
  EXPECT_TRUE(w.obstaclesInBox(spec.bounds).empty());
}

TEST(World, ObstaclesInBoxMatchesBruteForce) {
  const WorldSpec spec = testing::randomWorld(7, 120, 30.0);
  const World w(spec);
  Rng rng(8);
  for (int t = 0; t < 200; ++t) {
    Aabb q;
    q.min = Vec3(rng.uniform(-5, 30), rng.uniform(-5, 30), rng.uniform(-1, 4));
    q.max = q.min + Vec3(rng.uniform(0, 8), rng.uniform(0, 8), rng.uniform(0, 2));
    std::vector<int> expect;
    for (int k = 0; k < static_cast<int>(spec.obstacles.size()); ++k) {
      const Aabb b = boundingBox(spec.obstacles[k]);
      if ((b.min.array() <= q.max.array()).all() && (b.max.array() >= q.min.array()).all()) {
        expect.push_back(k);
      }
    }
    EXPECT_EQ(w.obstaclesInBox(q), expect);
  }
}

/// Minimum distance along ab by dense sampling (2 mm): at most 1 mm above the true minimum.
double sampledMinimum(const WorldSpec& spec, const World& w, const Vec3& a, const Vec3& b) {
  const int n = std::max(1, static_cast<int>((b - a).norm() / 2e-3));
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) m = std::min(m, bruteDistance(spec, a + (b - a) * i / n, kAir, w));
  return m;
}

TEST(World, SegmentClearMatchesDenseSampling) {
  const WorldSpec spec = testing::randomWorld(11, 40, 20.0);
  const World w(spec);
  Rng rng(12);
  int clear = 0, blocked = 0;
  for (int t = 0; t < 150; ++t) {
    const Vec3 a(rng.uniform(0, 20), rng.uniform(0, 20), rng.uniform(0, 4));
    const Vec3 b = a + Vec3(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-1, 1));
    const double clearance = rng.uniform(0.0, 0.5);
    const double m = sampledMinimum(spec, w, a, b);
    if (m > clearance && m <= clearance + 1e-3) continue;  // within the oracle's own resolution
    const bool expect = m > clearance;
    EXPECT_EQ(w.segmentClear(a, b, clearance), expect) << a.transpose() << " -> " << b.transpose();
    (expect ? clear : blocked)++;
  }
  EXPECT_GT(clear, 10);
  EXPECT_GT(blocked, 10);
}

TEST(World, SegmentGrazingAWall) {
  // A segment parallel to a wall face, 0.3 m away: clear at clearance 0.29, blocked at 0.31.
  WorldSpec spec;
  spec.bounds.max = Vec3(20, 20, 5);
  spec.obstacles.push_back(testing::makeBox({10, 10, 2}, {8, 1, 4}));
  const World w(spec);
  EXPECT_TRUE(w.segmentClear({5, 10.8, 1}, {15, 10.8, 1}, 0.29));
  EXPECT_FALSE(w.segmentClear({5, 10.8, 1}, {15, 10.8, 1}, 0.31));
  EXPECT_FALSE(w.segmentClear({10, 5, 1}, {10, 15, 1}, 0.0));      // through it
  EXPECT_TRUE(w.segmentClear({10, 5, 4.5}, {10, 15, 4.5}, 0.49));  // over it
}

TEST(World, IgnoreSkipsTheSurfaceObstacles) {
  WorldSpec spec;
  spec.bounds.max = Vec3(20, 20, 5);
  spec.obstacles.push_back(testing::makeBox({5, 5, 1}, {2, 2, 2}, 0, true));
  spec.obstacles.push_back(testing::makeBox({7, 5, 1}, {2, 2, 2}, 0, true));  // touches 0
  spec.obstacles.push_back(testing::makeBox({15, 5, 1}, {2, 2, 2}, 0, true));
  const World w(spec);
  ASSERT_EQ(w.surfaceOfObstacle(1), 0);
  const Vec3 on_top(6, 5, 2.0);
  EXPECT_NEAR(w.signedDistance(on_top), 0.0, 1e-12);
  int n = -1;
  EXPECT_NEAR(w.signedDistance(on_top, 0, &n), 8.0, 1e-12);  // the far box only
  EXPECT_EQ(n, 2);
  EXPECT_NEAR(w.signedDistance(on_top, 1), 8.0, 1e-12);  // any member names the component
  EXPECT_NEAR(w.signedDistance(on_top, kGround), 0.0, 1e-12);
  EXPECT_FALSE(w.segmentClear({4.5, 5, 2.3}, {7.5, 5, 2.3}, 0.5));
  EXPECT_TRUE(w.segmentClear({4.5, 5, 2.3}, {7.5, 5, 2.3}, 0.5, 0));
}

}  // namespace
}  // namespace tensegrone::world
