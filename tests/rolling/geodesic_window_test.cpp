// A leg's window on the ground's flood fill (GeodesicField's `window`, docs/benchmarks.md
// "Kilometre worlds"): inside it the field agrees with the whole-bounds one where the shortest way
// stays inside, its sides are walls, and the bounds' margin still counts from the bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "rolling_test_worlds.hpp"
#include "tensegrone/rolling/geodesic.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

/// 200 x 200 m; a 1 m thick wall along y = 100 from x = 0 to x = 150 (open beyond).
world::World field() {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(200, 200, 3)};
  Obstacle wall;
  wall.type = ShapeType::kBox;
  wall.center = Vec3(75, 100, 1);
  wall.size = Vec3(150, 1, 2);
  spec.obstacles = {wall, testing::cylinder(30, 40, 0.5, 2.0)};
  return world::World(spec);
}

TEST(GeodesicWindow, AgreesInsideWallsAtItsSidesAndKeepsTheBoundsMargin) {
  const world::World w = field();
  const double radius = 0.5, cell = 0.25;
  const Vec2 goal(40, 20), start(20, 60);
  const GeodesicField whole(w, radius, 0.4, cell, goal, 0.5, radius);
  const Aabb window{Vec3(10, 10, 0), Vec3(50, 70, 0)};
  const GeodesicField windowed(w, radius, 0.4, cell, goal, 0.5, radius, &window);
  // The shortest way from start to goal stays in the window (around the cylinder): same distance.
  ASSERT_TRUE(whole.reaches(start));
  ASSERT_TRUE(windowed.reaches(start));
  EXPECT_NEAR(windowed.gridDistance(start), whole.gridDistance(start), 1e-9);
  // Open floor: the octile grid distance lies within a few cells of the straight line.
  EXPECT_NEAR(whole.gridDistance(start), (goal - start).norm(), 0.1 * (goal - start).norm());

  // Beyond the wall the way round its open end (x > 150) leaves a window that stops at x = 140.
  const Vec2 north(20, 120), south(20, 80);
  const Aabb narrow{Vec3(0, 0, 0), Vec3(140, 200, 0)};
  const GeodesicField cut(w, radius, 0.4, cell, south, 0.5, radius, &narrow);
  const GeodesicField round(w, radius, 0.4, cell, south, 0.5, radius);
  EXPECT_TRUE(round.reaches(north));
  EXPECT_GT(round.gridDistance(north), 2 * 130.0);  // round the wall's end and back
  EXPECT_FALSE(cut.reaches(north));                 // the window's side is a wall

  // A window over the bounds' corner: cells within the margin of the bounds stay blocked.
  const Aabb corner{Vec3(-5, -5, 0), Vec3(10, 10, 0)};
  const GeodesicField edge(w, radius, 0.4, cell, Vec2(5, 5), 0.5, radius, &corner);
  EXPECT_TRUE(edge.reaches(Vec2(2, 2)));
  EXPECT_FALSE(edge.reaches(Vec2(0.2, 5)));  // 0.2 m from the bounds' side, within the margin
  EXPECT_EQ(edge.reaches(Vec2(0.2, 5)), whole.reaches(Vec2(0.2, 5)));
  // ... and not from the window's sides: 0.2 m inside the window's side but 10 m from the bounds'.
  EXPECT_TRUE(windowed.reaches(Vec2(10.2, 30)));
}

}  // namespace
}  // namespace tensegrone::rolling
