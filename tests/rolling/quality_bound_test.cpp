// The plan yardsticks: the best progress per roll against docs/tensegrity.md's table (and the
// branch-and-bound RollBound against plain enumeration), the ground geodesic against closed-form
// shortest paths, the energy bound against hand-worked cases.
#include "tensegrone/rolling/quality_bound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rolling_test_worlds.hpp"
#include "tensegrone/rolling/geodesic.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

// The plain 6 x 3^n enumeration the branch and bound must agree with.
double plainBest(const Tensegrity& t, const PrimitiveLibrary& lib, int n) {
  double best = 0.0;
  for (int f = 0; f < Tensegrity::kFaces; ++f) {
    std::vector<std::pair<PlanarState, int>> stack{{PlanarState{Vec2::Zero(), 0.0, f}, 0}};
    while (!stack.empty()) {
      const auto [s, depth] = stack.back();
      stack.pop_back();
      if (depth == n) {
        best = std::max(best, s.xy.norm());
        continue;
      }
      for (const Neighbour& nb : t.neighbours(s.face))
        stack.push_back({lib.apply(s, nb.face), depth + 1});
    }
  }
  return best;
}

TEST(QualityBound, BranchAndBoundRollBoundEqualsPlainEnumeration) {
  for (double apex : {45.0, 31.89}) {
    const Tensegrity t(0.8, apex);
    const PrimitiveLibrary lib = PrimitiveLibrary::geometric(t);
    const RollBound bound(t, lib, 8);
    double envelope = 0.0;
    for (int n = 1; n <= 8; ++n) {
      envelope = std::max(envelope, plainBest(t, lib, n));
      EXPECT_NEAR(bound.reach(n), envelope, 1e-12) << apex << " n " << n;
    }
  }
}

// docs/tensegrity.md "How fast rolling can be", column N = 14, to 0.0006 L.
TEST(QualityBound, BestProgressPerRollMatchesTheTableForThreeApexAngles) {
  const double l = 0.8;
  EXPECT_NEAR(bestProgressPerRoll(Tensegrity(l, 45.0)), 0.2934 * l, 0.0006 * l);
  EXPECT_NEAR(bestProgressPerRoll(Tensegrity(l, 48.19)), 0.2965 * l, 0.0006 * l);
  EXPECT_NEAR(bestProgressPerRoll(Tensegrity(l, 31.89)), 0.2817 * l, 0.0006 * l);
}

TEST(QualityBound, RollsBoundRoundsUp) {
  EXPECT_EQ(rollsBound(10.0, 0.25), 40);
  EXPECT_EQ(rollsBound(10.01, 0.25), 41);
  EXPECT_EQ(rollsBound(std::numeric_limits<double>::infinity(), 0.25), -1);
}

// Open ground: the straight line less the tolerance. A post across the line: the path bends round
// the post's clearance circle (radius R = post radius + inner radius + clearance), so its length is
// two tangents and an arc; the flood fill comes within 2 % (and is not below the circle's path by
// more than its cells' slack).
TEST(QualityBound, GroundGeodesicMatchesClosedFormPaths) {
  const Tensegrity t(0.8, 45.0);
  const double c = 0.05;
  {
    const world::World w(testing::postsWorld(Vec3(20, 10, 3), {}));
    EXPECT_NEAR(groundGeodesic(w, t, c, Vec2(2, 5), Vec2(18, 5), 0.5), 15.5, 0.1);
  }
  const double post = 1.0;
  const world::World w(testing::postsWorld(Vec3(20, 10, 3), {testing::cylinder(10, 5, post)}));
  const double r = post + innerRadius(t) + c;
  const double d = 8.0;  // start and goal 8 m either side of the post's centre
  const double tangent = std::sqrt(d * d - r * r);
  const double arc = r * (M_PI - 2.0 * std::acos(r / d));
  const double shortest = 2 * tangent + arc - 0.5;  // into the goal disc
  const double got = groundGeodesic(w, t, c, Vec2(2, 5), Vec2(18, 5), 0.5);
  EXPECT_GT(got, shortest - 0.1);
  EXPECT_LT(got, 1.02 * shortest);
  // A wall across the whole world: no ground path.
  Obstacle wall;
  wall.type = ShapeType::kBox;
  wall.center = Vec3(10, 5, 1);
  wall.size = Vec3(0.4, 10, 2);
  const world::World closed(testing::postsWorld(Vec3(20, 10, 3), {wall}));
  EXPECT_TRUE(std::isinf(groundGeodesic(closed, t, c, Vec2(2, 5), Vec2(18, 5), 0.5)));
}

TEST(QualityBound, EnergyBoundTakesTheCheaperOfNeverFlyingAndFlyingOnce) {
  Scenario s;
  s.start.position = Vec2(0, 0);
  s.goal.position = Vec3(30, 40, 0);  // 50 m straight
  s.robot.energy.roll_per_m = 1.0;
  s.robot.energy.fly_per_m = 10.0;
  s.robot.energy.takeoff = 100.0;
  s.robot.energy.landing = 20.0;
  EXPECT_DOUBLE_EQ(energyBound(s, 70.0), 70.0);    // rolling 70 m beats 100 + 20 + 50
  EXPECT_DOUBLE_EQ(energyBound(s, 500.0), 170.0);  // the flight's bound
  s.goal.on = 0;                                   // a goal on a top: it must fly
  EXPECT_DOUBLE_EQ(energyBound(s, 70.0), 170.0);
  s.robot.can_fly = false;
  s.goal.on = kGround;
  EXPECT_DOUBLE_EQ(energyBound(s, 500.0), 500.0);
}

}  // namespace
}  // namespace tensegrone::rolling
