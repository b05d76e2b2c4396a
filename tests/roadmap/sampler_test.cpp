#include "tensegrone/roadmap/sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "worlds.hpp"

namespace tensegrone::roadmap {
namespace {

using testing::box;
using testing::makeQuery;
using testing::makeWorld;

std::map<SurfaceId, int> countLabels(const LabeledSampler& sampler, int draws, std::uint64_t seed) {
  Rng rng(seed);
  std::map<SurfaceId, int> counts;
  std::vector<LabeledSample> out;
  for (int i = 0; i < draws; ++i) {
    out.clear();
    sampler.draw(rng, out);
    for (const LabeledSample& s : out) ++counts[s.label];
  }
  return counts;
}

// Expected count for a Poisson-like binomial count; the test allows 4.5 standard deviations.
void expectNear(int count, double expected) {
  EXPECT_NEAR(count, expected, 4.5 * std::sqrt(expected)) << "expected " << expected;
}

// Side view (x-z), no rollable ground; two rollable tops at different heights:
//
//   z=4 +----------------------------------+
//       |        A (6x4, h 1.5)            |
//       |     +------+        B (3x3, h 2.5)
//       |     |      |          +---+      |
//   z=0 +-----+------+----------+---+------+  x = 0..20
//
// A sample lands on a top at density theta/V per draw over the top's feasible area (the footprint
// disk inside it: each side shrunk by the footprint radius), so the count is an exact expectation.
TEST(LabeledSampler, SurfaceCountsAreProportionalToFeasibleArea) {
  const world::World world =
      makeWorld(Vec3(20, 20, 4), {box(6, 6, 6, 4, 1.5, true), box(14, 14, 3, 3, 2.5, true)}, false);
  RoadmapQuery query = makeQuery(Vec2(6, 6), Vec2(14, 14));
  query.can_fly = false;
  const ModeVisibility vis(world, query);
  const double theta = 1.0;
  const LabeledSampler sampler(vis, theta);
  const int draws = 400000;
  const auto counts = countLabels(sampler, draws, 7);
  const double r = query.footprint_radius;
  // A robot that cannot fly draws only in the surfaces' layer: from the lower top (1.5 m) to theta
  // above the higher one (2.5 m).
  const double volume = 20.0 * 20.0 * (2.5 + theta - 1.5);
  const double area_a = (6 - 2 * r) * (4 - 2 * r);
  const double area_b = (3 - 2 * r) * (3 - 2 * r);
  ASSERT_EQ(counts.size(), 2u);
  expectNear(counts.at(0), draws * theta * area_a / volume);
  expectNear(counts.at(1), draws * theta * area_b / volume);
  EXPECT_EQ(counts.count(kAir), 0u);
}

// Every sample is where the robot can be: surface samples rest at the surface height plus the
// centre height with their footprint supported; air samples clear by body radius + clearance.
TEST(LabeledSampler, SamplesAreFeasibleAndLabeled) {
  const world::World world = makeWorld(Vec3(20, 20, 5), {box(10, 10, 4, 4, 2.0, true)});
  const RoadmapQuery query = makeQuery(Vec2(2, 2), Vec2(18, 18));
  const ModeVisibility vis(world, query);
  const LabeledSampler sampler(vis, 1.0);
  Rng rng(3);
  std::vector<LabeledSample> out;
  for (int i = 0; i < 5000; ++i) sampler.draw(rng, out);
  int on_top = 0, on_ground = 0, in_air = 0;
  for (const LabeledSample& s : out) {
    if (s.label == kAir) {
      ++in_air;
      EXPECT_GE(world.signedDistance(s.position), vis.airRadius());
      EXPECT_GE(s.position.z(), vis.airRadius());
    } else {
      const double h = s.label == kGround ? 0.0 : 2.0;
      EXPECT_NEAR(s.position.z(), h + query.centre_height, 1e-12);
      EXPECT_TRUE(world.diskOnSurface(s.label, s.position.head<2>(), query.footprint_radius));
      ++(s.label == kGround ? on_ground : on_top);
    }
  }
  EXPECT_GT(on_top, 0);
  EXPECT_GT(on_ground, 0);
  EXPECT_GT(in_air, on_ground);
}

// In an empty world the air's feasible volume is the bounds shrunk by the body radius at the sides
// and top and by body radius + clearance above the ground.
TEST(LabeledSampler, AirCountIsProportionalToFreeVolume) {
  const world::World world = makeWorld(Vec3(10, 10, 5), {}, false);
  const RoadmapQuery query = makeQuery(Vec2(2, 2), Vec2(8, 8));
  const ModeVisibility vis(world, query);
  const LabeledSampler sampler(vis, 1.0);
  const int draws = 100000;
  const auto counts = countLabels(sampler, draws, 11);
  const double r = query.body_radius;
  const double free_volume = (10 - 2 * r) * (10 - 2 * r) * (5 - r - vis.airRadius());
  ASSERT_EQ(counts.size(), 1u);
  const double p = free_volume / 500.0;
  EXPECT_NEAR(counts.at(kAir), draws * p, 4.5 * std::sqrt(draws * p * (1 - p)));
}

TEST(LabeledSampler, SameSeedSameSamples) {
  const world::World world = makeWorld(Vec3(20, 20, 5), {box(10, 10, 4, 4, 2.0, true)});
  const RoadmapQuery query = makeQuery(Vec2(2, 2), Vec2(18, 18));
  const ModeVisibility vis(world, query);
  const LabeledSampler sampler(vis, 1.0);
  Rng a(5), b(5);
  std::vector<LabeledSample> sa, sb;
  for (int i = 0; i < 500; ++i) {
    sampler.draw(a, sa);
    sampler.draw(b, sb);
  }
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].position, sb[i].position);
    EXPECT_EQ(sa[i].label, sb[i].label);
  }
}

}  // namespace
}  // namespace tensegrone::roadmap
