// The query region (docs/roadmap.md, Query region): sampling and guards in a corridor around the
// segment from start to goal, grown until they are joined; the whole world's roadmap where the
// region covers it; on by default only for a trip local to its world.
#include <gtest/gtest.h>

#include <cmath>

#include "tensegrone/io/roadmap_json.hpp"
#include "tensegrone/roadmap/roadmap.hpp"
#include "tensegrone/roadmap/visibility_roadmap.hpp"
#include "worlds.hpp"

namespace tensegrone::roadmap {
namespace {

using testing::box;
using testing::makeQuery;
using testing::makeWorld;

Roadmap build(const world::World& world, const RoadmapQuery& query, double margin,
              std::uint64_t seed = 1) {
  RoadmapSettings s;
  s.region_margin_m = margin;
  s.max_time_s = 600.0;  // the roadmap's own clock would cut a loaded sanitizer build short
  Rng rng(seed);
  return buildRoadmap(world, query, s, rng, Termination{});
}

/// Distance from p to the segment f1 f2, by sampling the segment finely: an oracle apart from
/// RoadmapRegion::contains.
double toSegment(const Vec2& p, const Vec2& f1, const Vec2& f2) {
  double best = 1e300;
  for (int i = 0; i <= 20000; ++i)
    best = std::min(best, (f1 + (f2 - f1) * (i / 20000.0) - p).norm());
  return best;
}

// An open 200 x 200 m ground with a few pillars: a 20 m trip needs none of the far corners.
class OpenField : public ::testing::Test {
 protected:
  world::World world = makeWorld(
      Vec3(200, 200, 8), {testing::pillar(30, 103, 1.0, 4.0), testing::pillar(150, 40, 1.0, 4.0)});
  RoadmapQuery query = makeQuery(Vec2(20, 100), Vec2(40, 100));
};

TEST_F(OpenField, AShortTripSamplesOnlyItsCorridor) {
  const Roadmap whole = build(world, query, -1.0);
  const Roadmap local = build(world, query, 5.0);
  ASSERT_FALSE(local.region.whole_world);
  EXPECT_EQ(local.region.rounds, 1);
  EXPECT_DOUBLE_EQ(local.region.half_width, 5.0);
  ASSERT_FALSE(local.guide_paths.empty());
  // Every node within the corridor, surface samples up to theta_local (1 m) outside.
  const Vec2 f1(20, 100), f2(40, 100);
  for (const RoadmapNode& n : local.nodes)
    EXPECT_LE(toSegment(n.position.head<2>(), f1, f2), 5.0 + 1.0 + 1e-3) << n.position.transpose();
  // Its area is 2 * 5 * 20 + pi * 25 = 278.5 m^2: 278.5 * 8 m * 0.12 < min_samples, against 38400.
  EXPECT_NEAR(regionArea(world.bounds(), local.region), 200.0 + kPi * 25.0, 2.0);
  EXPECT_EQ(sampleBudget(RoadmapSettings{}, world.bounds(), local.region), 600);
  EXPECT_LE(local.samples, 600);
  EXPECT_LT(local.samples, whole.samples / 5);
  EXPECT_TRUE(whole.region.whole_world);
  const std::string file = io::writeRoadmapJson(local, "open", 1);
  EXPECT_NE(file.find("\"shape\": \"corridor\""), std::string::npos);
  EXPECT_NE(file.find("\"half_width\": 5.0"), std::string::npos);
}

// By default (margin 0) the region is on only where its 20 m corridor covers at most half of the
// bounds: here 2 * 20 * 20 + pi * 400 = 2057 m^2 of 40000; on a 40 x 40 m world the same trip's
// corridor holds more than half of its 1600 m^2, so that roadmap is the whole world's.
TEST_F(OpenField, TheRegionIsOnByDefaultOnlyForALocalTrip) {
  EXPECT_DOUBLE_EQ(firstMargin(RoadmapSettings{}, world.bounds(), query), kAutoRegionMargin);
  const Roadmap byDefault = build(world, query, 0.0);
  ASSERT_FALSE(byDefault.region.whole_world);
  EXPECT_DOUBLE_EQ(byDefault.region.half_width, 20.0);
  const world::World small = makeWorld(Vec3(40, 40, 8), {testing::pillar(20, 23, 1.0, 4.0)});
  const RoadmapQuery across = makeQuery(Vec2(10, 20), Vec2(30, 20));
  EXPECT_DOUBLE_EQ(firstMargin(RoadmapSettings{}, small.bounds(), across), 0.0);
  EXPECT_TRUE(build(small, across, 0.0).region.whole_world);
  RoadmapSettings none;
  none.region_margin_m = -1.0;
  EXPECT_LT(firstMargin(none, world.bounds(), query), 0.0);
}

// A margin whose corridor holds the bounds is the whole world's roadmap, draw for draw.
TEST_F(OpenField, ARegionCoveringTheWorldIsTheWholeWorldsRoadmap) {
  const Roadmap whole = build(world, query, -1.0);
  const Roadmap covering = build(world, query, 1000.0);
  EXPECT_TRUE(covering.region.whole_world);
  EXPECT_EQ(covering.samples, whole.samples);
  ASSERT_EQ(covering.nodes.size(), whole.nodes.size());
  for (std::size_t i = 0; i < whole.nodes.size(); ++i)
    EXPECT_EQ(covering.nodes[i].position, whole.nodes[i].position) << i;
  ASSERT_EQ(covering.edges.size(), whole.edges.size());
  ASSERT_EQ(covering.guide_paths.size(), whole.guide_paths.size());
  for (std::size_t i = 0; i < whole.guide_paths.size(); ++i)
    EXPECT_EQ(covering.guide_paths[i].cost, whole.guide_paths[i].cost) << i;
}

// Top view: a wall W from y = 0 to y = 50 of a 100 x 60 m world; the only roll from S to G goes
// round its end at y = 50..60. A rolling robot's first corridor (margin 2 m) cannot join them; the
// region grows until it holds the detour: a point at (50, 51) is 41 m from the segment S G, so the
// half width must reach 41 m.
//
//   y=60 +-----------+-----------+
//        |           |           |
//   y=50 |          |W|          |
//        |  S       |W|       G  |
//   y=0  +----------+-+----------+
TEST(QueryRegion, GrowsUntilStartAndGoalAreJoined) {
  const world::World world = makeWorld(Vec3(100, 60, 8), {box(50, 25, 1, 50, 5.0, false)});
  RoadmapQuery query = makeQuery(Vec2(40, 10), Vec2(60, 10));
  query.can_fly = false;
  const Roadmap r = build(world, query, 2.0);
  EXPECT_GT(r.region.rounds, 1);
  if (!r.region.whole_world) {
    EXPECT_GE(r.region.half_width, 41.0);
  }
  ASSERT_FALSE(r.guide_paths.empty());
  EXPECT_EQ(r.guide_paths.front().graph, "ground");
  for (const GuideLeg& leg : r.guide_paths.front().legs)
    for (const Vec3& p : leg.polyline) EXPECT_NE(leg.mode, Mode::kFly) << p.transpose();
}

// A growth factor that does not grow goes to the whole world after the first region.
TEST(QueryRegion, AFactorOfOneGoesToTheWholeWorld) {
  const world::World world = makeWorld(Vec3(100, 60, 8), {box(50, 25, 1, 50, 5.0, false)});
  RoadmapQuery query = makeQuery(Vec2(40, 10), Vec2(60, 10));
  query.can_fly = false;
  RoadmapSettings s;
  s.region_margin_m = 2.0;
  s.region_growth = 1.0;
  Rng rng(3);
  const Roadmap r = buildRoadmap(world, query, s, rng, Termination{});
  EXPECT_TRUE(r.region.whole_world);
  EXPECT_EQ(r.region.rounds, 2);
  EXPECT_FALSE(r.guide_paths.empty());
}

}  // namespace
}  // namespace tensegrone::roadmap
