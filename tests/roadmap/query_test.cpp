// The roadmap's query of a scenario, and a query without the robot's radius.
#include "tensegrone/roadmap/query.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "worlds.hpp"

namespace tensegrone::roadmap {
namespace {

TEST(Query, CentresSitTheirCentreHeightAboveTheirSurfaces) {
  Scenario s;
  s.world.bounds.min = Vec3(0, 0, -1);
  s.world.bounds.max = Vec3(20, 10, 8);
  Obstacle top;
  top.type = ShapeType::kBox;
  top.center = Vec3(15, 5, 0);
  top.size = Vec3(4, 4, 2);  // top at z = 1
  top.top_rollable = true;
  s.world.obstacles.push_back(top);
  s.start.position = Vec2(2, 5);
  s.goal.position = Vec3(15, 5, 0);
  s.goal.on = 0;
  const world::World w(s.world);
  const RoadmapQuery q = queryOf(s, w, BodyFigures{0.45, 0.3, 0.34, 0.35});
  EXPECT_EQ(q.start, Vec3(2, 5, -1 + 0.34));
  EXPECT_EQ(q.goal, Vec3(15, 5, 1 + 0.35));
  EXPECT_EQ(q.body_radius, 0.45);
  EXPECT_EQ(q.footprint_radius, 0.3);
  EXPECT_EQ(q.centre_height, 0.34);
}

TEST(Query, TheBodyRadiusHasNoDefault) {
  const world::World w = testing::makeWorld(Vec3(10, 10, 5), {});
  RoadmapQuery q = testing::makeQuery(Vec2(2, 2), Vec2(8, 8));
  q.body_radius = RoadmapQuery().body_radius;
  Rng rng(1);
  EXPECT_THROW(buildRoadmap(w, q, RoadmapSettings(), rng, Termination()), std::invalid_argument);
}

}  // namespace
}  // namespace tensegrone::roadmap
