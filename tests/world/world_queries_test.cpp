// The World queries callers above world use instead of its obstacle list (nearby, topIn,
// standingFootprints, markOccupied), against brute force over every obstacle of the spec.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tensegrone/core/random.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A random world plus standing rollable boxes, two of them touching (one component of two
/// obstacles), so that ignoring a surface skips more than one obstacle.
WorldSpec worldWithTops(std::uint64_t seed) {
  WorldSpec spec = testing::randomWorld(seed, 40, 20.0);
  spec.obstacles.push_back(testing::makeBox({5, 5, 0.5}, {2, 2, 1}, 0, true));
  spec.obstacles.push_back(testing::makeBox({7, 5, 0.5}, {2, 2, 1}, 0, true));
  spec.obstacles.push_back(testing::makeBox({14, 12, 1.0}, {3, 2, 2}, 30, true));
  spec.obstacles.push_back(testing::makeCylinder({10, 16}, 1.2, 0.0, 0.8, true));
  return spec;
}

bool boxesMeet(const Aabb& a, const Aabb& b) {
  return (a.min.array() <= b.max.array()).all() && (a.max.array() >= b.min.array()).all();
}

TEST(WorldQueries, NearbyHoldsTheObstaclesMeetingTheBoxButTheIgnoredSurfaces) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const WorldSpec spec = worldWithTops(seed);
    const World w(spec);
    const SurfaceId top = w.surfaceOfObstacle(static_cast<int>(spec.obstacles.size()) - 4);
    ASSERT_NE(top, kAir);
    ASSERT_EQ(w.surfaceOfObstacle(static_cast<int>(spec.obstacles.size()) - 3), top);
    Rng rng(seed + 7);
    Nearby near;
    for (int t = 0; t < 200; ++t) {
      const Vec3 p(rng.uniform(0, 20), rng.uniform(0, 20), rng.uniform(0, 4));
      const double half = rng.uniform(0.2, 3.0);
      const Aabb box{p.array() - half, p.array() + half};
      for (const SurfaceId ignore : {kAir, kGround, top}) {
        w.nearby(box, ignore, &near);
        std::vector<std::string> want;
        double brute = kInf;
        for (int k = 0; k < static_cast<int>(spec.obstacles.size()); ++k) {
          if (ignore == top && w.surfaceOfObstacle(k) == top) continue;
          const double d = signedDistance(spec.obstacles[k], p).distance;
          if (boxesMeet(boundingBox(spec.obstacles[k]), box)) {
            want.push_back("obstacle " + std::to_string(k));
          } else {
            EXPECT_GT(d, 0.0);  // an obstacle whose box misses the box cannot hold p
          }
          brute = std::min(brute, d);
        }
        std::vector<std::string> got;
        for (std::size_t i = 0; i < near.shapes().size(); ++i) got.push_back(near.name(i));
        EXPECT_EQ(got, want) << "seed " << seed << " t " << t << " ignore " << ignore;
        // Every obstacle within `half` of the box's centre is in the set: the distances agree.
        if (brute < half) {
          EXPECT_DOUBLE_EQ(near.distance(p), brute) << p.transpose();
        }
      }
    }
  }
}

TEST(WorldQueries, TopInIsTheHighestBoxTopMeetingTheRegion) {
  const WorldSpec spec = worldWithTops(4);
  const World w(spec);
  Rng rng(11);
  int empty = 0;
  for (int t = 0; t < 300; ++t) {
    const Vec2 c(rng.uniform(-2, 22), rng.uniform(-2, 22));
    const double half = rng.uniform(0.1, 2.0);
    const Aabb column{Vec3(c.x() - half, c.y() - half, 0), Vec3(c.x() + half, c.y() + half, 4)};
    double want = -kInf;
    for (const Obstacle& o : spec.obstacles)
      if (boxesMeet(boundingBox(o), column)) want = std::max(want, boundingBox(o).max.z());
    EXPECT_EQ(w.topIn(column), want) << c.transpose();
    empty += want == -kInf;
  }
  EXPECT_GT(empty, 0);  // both cases met
  EXPECT_LT(empty, 300);
}

TEST(WorldQueries, StandingFootprintsAreWhatStandsOnTheGroundHighEnough) {
  const WorldSpec spec = worldWithTops(5);
  const World w(spec);
  for (const double min_top : {0.0, 0.9, 1.5}) {
    std::vector<Obstacle> want;
    for (const Obstacle& o : spec.obstacles) {
      const Aabb b = boundingBox(o);
      if (o.type != ShapeType::kSphere && b.min.z() <= 1e-9 && b.max.z() >= min_top)
        want.push_back(o);
    }
    const std::vector<Footprint> got = w.standingFootprints(min_top);
    ASSERT_EQ(got.size(), want.size()) << min_top;
    Rng rng(3);
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].box.min, boundingBox(want[i]).min);
      EXPECT_EQ(got[i].box.max, boundingBox(want[i]).max);
      for (int t = 0; t < 20; ++t) {
        const Vec2 xy(rng.uniform(0, 20), rng.uniform(0, 20));
        EXPECT_EQ(got[i].signedDistance(xy), footprintSignedDistance(want[i], xy));
      }
    }
  }
  // The cylinder (z from 0 to 0.8) stands at 0.8 but not at 0.9.
  EXPECT_GT(w.standingFootprints(0.8).size(), w.standingFootprints(0.9).size());
}

TEST(WorldQueries, MarkOccupiedMarksTheVoxelsWhoseCentresAreInside) {
  const WorldSpec spec = worldWithTops(6);
  const World w(spec);
  const VoxelGrid grid{Vec3(2.013, 3.007, -0.21), 0.17, Eigen::Vector3i(60, 50, 26)};
  std::vector<std::uint8_t> occ(grid.size(), 0);
  ASSERT_TRUE(w.markOccupied(grid, occ, Termination()));
  int inside = 0;
  for (int k = 0; k < grid.dims.z(); ++k)
    for (int j = 0; j < grid.dims.y(); ++j)
      for (int i = 0; i < grid.dims.x(); ++i) {
        const Vec3 c = grid.centerOf({i, j, k});
        double d = kInf;
        for (const Obstacle& o : spec.obstacles) d = std::min(d, signedDistance(o, c).distance);
        const bool in = d < 0.0;
        inside += in;
        EXPECT_EQ(occ[grid.index({i, j, k})] != 0, in) << c.transpose();
      }
  EXPECT_GT(inside, 100);
}

}  // namespace
}  // namespace tensegrone::world
