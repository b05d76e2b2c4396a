#include "tensegrone/roadmap/visibility.hpp"

#include <gtest/gtest.h>

#include "worlds.hpp"

namespace tensegrone::roadmap {
namespace {

using testing::box;
using testing::makeQuery;
using testing::makeWorld;
using testing::pillar;

// Top view (20 x 10 m, 6 m high):
//
//   y=10 +--------------------------------+
//        |      T1            T2          |   T1: top (4x4, h 1) at (5, 5), rollable
//        |    [####]        [####]   ()   |   T2: top (4x4, h 1) at (12, 5), rollable, 3 m from T1
//        |    [####]        [####]   P    |   P: pillar r 0.5 at (17, 5), 6 m tall
//   y=0  +--------------------------------+
class VisibilityWorld : public ::testing::Test {
 protected:
  world::World world =
      makeWorld(Vec3(20, 10, 6),
                {box(5, 5, 4, 4, 1.0, true), box(12, 5, 4, 4, 1.0, true), pillar(17, 5, 0.5, 6)});
  RoadmapQuery query = makeQuery(Vec2(1, 1), Vec2(19, 9));
  ModeVisibility vis{world, query};
  double top_z = 1.0 + query.centre_height;
  double ground_z = query.centre_height;
};

TEST_F(VisibilityWorld, RollStaysOnOneSupportedSurface) {
  EXPECT_EQ(world.surfaceOfObstacle(0), 0);
  EXPECT_EQ(world.surfaceOfObstacle(1), 1);
  const auto on_t1 = vis.link({4, 4, top_z}, 0, {6, 6, top_z}, 0);
  ASSERT_TRUE(on_t1);
  EXPECT_EQ(on_t1->kind, LinkKind::kRoll);
  // Across the gap between the tops: different surfaces, and never a roll.
  EXPECT_FALSE(vis.link({6, 5, top_z}, 0, {11, 5, top_z}, 1));
  // A roll from one edge of T1 over its far edge leaves the footprint: not supported.
  EXPECT_FALSE(vis.link({4, 5, top_z}, 0, {6.9, 5, top_z}, 0) &&
               !vis.surfaceFree(0, {6.9, 5, top_z}));
  EXPECT_FALSE(vis.surfaceFree(0, {6.9, 5, top_z}));
}

TEST_F(VisibilityWorld, GroundRollAvoidsObstacles) {
  EXPECT_TRUE(vis.link({1, 1, ground_z}, kGround, {19, 1, ground_z}, kGround));
  // Through the pillar: blocked; beside it, with body radius + rolling clearance: clear.
  EXPECT_FALSE(vis.link({16, 2, ground_z}, kGround, {18, 8, ground_z}, kGround));
  EXPECT_TRUE(vis.link({15.5, 2, ground_z}, kGround, {15.5, 8, ground_z}, kGround));
}

TEST_F(VisibilityWorld, TakeoffClimbsVerticallyThenFlies) {
  const Vec3 s(5, 5, top_z), a(9, 8, 4);
  const auto up = vis.link(s, 0, a, kAir);
  ASSERT_TRUE(up);
  EXPECT_EQ(up->kind, LinkKind::kTakeoff);
  ASSERT_EQ(up->polyline.size(), 3u);
  EXPECT_TRUE(up->polyline[1].isApprox(Vec3(5, 5, 4)));
  const auto down = vis.link(a, kAir, s, 0);
  ASSERT_TRUE(down);
  EXPECT_EQ(down->kind, LinkKind::kLanding);
  EXPECT_TRUE(down->polyline.front().isApprox(a));
  EXPECT_TRUE(down->polyline.back().isApprox(s));
  // Straight up from a top: the climb keeps the clearance from its own support by rising.
  EXPECT_TRUE(vis.link(s, 0, {5, 5, 4}, kAir));
  EXPECT_TRUE(vis.link({5, 5, 4}, kAir, s, 0));
  // Under the pillar's shadow there is no climb: an air point beyond it is not reachable straight.
  EXPECT_FALSE(vis.link({15, 5, ground_z}, kGround, {19, 5, 3}, kAir));
}

TEST_F(VisibilityWorld, ModesOfTheRobotDecideWhichLinksExist) {
  RoadmapQuery roll_only = query;
  roll_only.can_fly = false;
  const ModeVisibility rv(world, roll_only);
  EXPECT_FALSE(rv.link({1, 1, ground_z}, kGround, {1, 1, 3}, kAir));
  EXPECT_FALSE(rv.link({1, 1, 3}, kAir, {1, 9, 3}, kAir));
  RoadmapQuery fly_only = query;
  fly_only.can_roll = false;
  const ModeVisibility fv(world, fly_only);
  EXPECT_FALSE(fv.link({1, 1, ground_z}, kGround, {1, 9, ground_z}, kGround));
  EXPECT_TRUE(fv.link({1, 1, ground_z}, kGround, {1, 1, 3}, kAir));
}

TEST(TravelCost, FollowsTheEnergyModel) {
  EnergyModel e;  // roll 1/m, fly 3/m, climb 2/m, takeoff 10, landing 5
  const Polyline up{{0, 0, 0.3}, {0, 0, 3.3}, {4, 0, 3.3}};  // 3 m up, 4 m across
  EXPECT_DOUBLE_EQ(travelCost(LinkKind::kTakeoff, up, e), 10 + 3 * 7 + 2 * 3);
  const Link back = reversed({LinkKind::kTakeoff, up});
  EXPECT_EQ(back.kind, LinkKind::kLanding);
  EXPECT_DOUBLE_EQ(travelCost(back.kind, back.polyline, e), 5 + 3 * 7);
  EXPECT_DOUBLE_EQ(travelCost(LinkKind::kRoll, {{0, 0, 0}, {3, 4, 0}}, e), 5.0);
  EXPECT_DOUBLE_EQ(travelCost(LinkKind::kFly, {{0, 0, 1}, {0, 3, 5}, {0, 3, 2}}, e), 3 * 8 + 2 * 4);
}

}  // namespace
}  // namespace tensegrone::roadmap
