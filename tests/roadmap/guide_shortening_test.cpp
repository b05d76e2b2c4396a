// Guide paths pulled tight: checked against the analytic shortest path around a wall's end and
// with the world's exact segment test, independent of the roadmap's link tests.
#include "tensegrone/roadmap/guide_shortening.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "worlds.hpp"

namespace tensegrone::roadmap {
namespace {

using testing::box;
using testing::makeQuery;
using testing::makeWorld;

double length(const Polyline& p) { return polylineLength(p); }

// Top view (20 x 14 m): a thin wall x = 9.9..10.1 from the bottom edge up to y = 7; start S and
// goal G below its end, a zig-zag guide over the top.
//
//   |        ____            |
//   |       /    \           |
//   |      /  |   \          |
//   |  S  /   |    \  G      |
//   |   \/    |     \/       |
//
// The centre keeps R = body radius + rolling clearance from the wall: the shortest path is the
// tangent from S to the circle of radius R about the corner (9.9, 7), the arc over it, 0.2 m
// along the wall's top, the arc about (10.1, 7) and the tangent to G.
TEST(GuideShortening, RollLegAroundAWallEndComesWithinOnePercentOfTheShortestPath) {
  const world::World w = makeWorld(Vec3(20, 14, 4), {box(10, 3.5, 0.2, 7, 3, false)});
  const RoadmapQuery q = makeQuery(Vec2(5, 4), Vec2(15, 4));
  const ModeVisibility v(w, q);
  const double z = q.centre_height;
  GuideLeg leg;
  leg.polyline = {Vec3(5, 4, z),   Vec3(7, 2, z),  Vec3(8, 10, z),
                  Vec3(12, 11, z), Vec3(13, 2, z), Vec3(15, 4, z)};
  const double r = q.body_radius + q.rolling_clearance;
  for (std::size_t i = 0; i + 1 < leg.polyline.size(); ++i)
    ASSERT_TRUE(w.segmentClear(leg.polyline[i], leg.polyline[i + 1], r, kGround));

  const Polyline out = shortenLeg(v, leg);
  const double d = std::hypot(4.9, 3.0);
  const double alpha = std::atan2(3.0, 4.9) + std::asin(r / d);
  const double shortest = 2 * std::sqrt(d * d - r * r) + 0.2 + 2 * alpha * r;
  EXPECT_GE(length(out), shortest - 1e-6);
  EXPECT_LE(length(out), 1.01 * shortest);
  EXPECT_LT(length(out), 0.7 * length(leg.polyline));
  EXPECT_EQ(out.front(), leg.polyline.front());
  EXPECT_EQ(out.back(), leg.polyline.back());
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    EXPECT_TRUE(w.segmentClear(out[i], out[i + 1], r, kGround)) << i;
    EXPECT_NEAR(out[i].z(), z, 1e-12);
  }
}

TEST(GuideShortening, StraightLegWithoutObstaclesBecomesOneSegment) {
  const world::World w = makeWorld(Vec3(20, 14, 4), {});
  const RoadmapQuery q = makeQuery(Vec2(2, 2), Vec2(18, 12));
  const ModeVisibility v(w, q);
  const double z = q.centre_height;
  GuideLeg leg;
  leg.polyline = {Vec3(2, 2, z), Vec3(3, 9, z), Vec3(11, 3, z), Vec3(18, 12, z)};
  const Polyline out = shortenLeg(v, leg);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(length(out), std::hypot(16.0, 10.0), 1e-9);
}

// A flight: rest, climb, three air points swerving round a pillar, descent, rest. The resting
// points and the climbs stay; the air part is shortened and clear of the pillar by the air radius.
TEST(GuideShortening, FlyLegKeepsItsClimbsAndShortensInTheAir) {
  const world::World w = makeWorld(Vec3(20, 14, 6), {testing::pillar(10, 7, 0.5, 6)});
  const RoadmapQuery q = makeQuery(Vec2(2, 7), Vec2(18, 7));
  const ModeVisibility v(w, q);
  const double z = q.centre_height;
  GuideLeg leg;
  leg.mode = Mode::kFly;
  leg.surface = kAir;
  leg.polyline = {Vec3(2, 7, z),  Vec3(2, 7, 3),  Vec3(6, 12, 3), Vec3(10, 13, 3),
                  Vec3(14, 1, 3), Vec3(18, 7, 3), Vec3(18, 7, z)};
  ASSERT_FALSE(v.airFree(leg.polyline.front()));
  const Polyline out = shortenLeg(v, leg);
  ASSERT_GE(out.size(), 4u);
  EXPECT_EQ(out[0], leg.polyline[0]);
  EXPECT_EQ(out[1], leg.polyline[1]);
  EXPECT_EQ(out[out.size() - 2], leg.polyline[5]);
  EXPECT_EQ(out.back(), leg.polyline.back());
  EXPECT_LT(length(out), length(leg.polyline) - 5.0);
  for (std::size_t i = 1; i + 2 < out.size(); ++i)
    EXPECT_TRUE(w.segmentClear(out[i], out[i + 1], v.airRadius(), kAir)) << i;
}

TEST(GuideShortening, PathCostsFollowTheShortenedLegsAndTheRoadmapPolylineStays) {
  const world::World w = makeWorld(Vec3(20, 14, 4), {});
  RoadmapQuery q = makeQuery(Vec2(2, 2), Vec2(18, 12));
  q.energy.roll_per_m = 3.0;
  const ModeVisibility v(w, q);
  const double z = q.centre_height;
  GuidePath path;
  GuideLeg leg;
  leg.polyline = {Vec3(2, 2, z), Vec3(3, 9, z), Vec3(18, 12, z)};
  leg.cost = 3.0 * length(leg.polyline);
  path.legs = {leg};
  path.cost = leg.cost;
  const GuidePath out = shortenGuidePath(v, path);
  EXPECT_EQ(out.legs[0].roadmap_polyline, leg.polyline);
  EXPECT_NEAR(out.legs[0].cost, 3.0 * std::hypot(16.0, 10.0), 1e-9);
  EXPECT_NEAR(out.cost, out.legs[0].cost, 1e-12);
}

}  // namespace
}  // namespace tensegrone::roadmap
