// The reference A* against exhaustive search over every roll sequence of up to 8 rolls.
#include "tensegrone/rolling/reference_search.hpp"

#include <gtest/gtest.h>

#include "rolling_test_worlds.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

//  y 6 +--------------------+
//      |      (c1)          |
//      |  start  [b]  (c2)  |
//    0 +--------------------+ x 8
world::World smallWorld() {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(8, 6, 3)};
  auto cylinder = [](double x, double y, double r) { return testing::cylinder(x, y, r, 1.5); };
  Obstacle b;
  b.type = ShapeType::kBox;
  b.center = Vec3(4, 3, 0.5);
  b.size = Vec3(0.6, 1.2, 1.0);
  spec.obstacles = {cylinder(3, 4.3, 0.35), b, cylinder(5.5, 2.5, 0.3)};
  return world::World(spec);
}

TEST(RollBound, MatchesTheDocumentsTableAndIsAdmissible) {
  const Tensegrity t(0.8, 45.0);
  const auto lib = PrimitiveLibrary::geometric(t);
  const RollBound bound(t, lib, 7);
  EXPECT_NEAR(bound.reach(1) / 0.8, 0.469, 0.0006);
  EXPECT_NEAR(bound.reach(2) / 0.8 / 2, 0.325, 0.0006);
  EXPECT_NEAR(bound.reach(4) / 0.8 / 4, 0.302, 0.0006);
  EXPECT_EQ(bound.rolls(0.0), 0);
  EXPECT_EQ(bound.rolls(bound.reach(1)), 1);
  EXPECT_EQ(bound.rolls(bound.reach(1) + 1e-9), 2);
  // Never above the document's long-run bound D / (0.2934 L) (rounded up).
  for (double d = 0.1; d < 40.0; d *= 1.37)
    EXPECT_LE(bound.rolls(d), std::ceil(d / (0.2934 * 0.8)));
  // And monotone.
  for (double d = 0.0; d < 10.0; d += 0.05) EXPECT_LE(bound.rolls(d), bound.rolls(d + 0.05));
}

TEST(ReferenceSearch, OptimalAgainstExhaustiveOnShortLegs) {
  const world::World w = smallWorld();
  const Tensegrity t(0.8, 45.0);
  const auto lib = PrimitiveLibrary::geometric(t);
  const RollingCollision coll(w, t, kGround, 0.05);
  const RollSpace space(t, lib, coll);
  const RollBound bound(t, lib);
  SearchOptions settings;
  settings.max_expansions = 8000;
  Rng rng(21);
  int solved = 0, cases = 0;
  while (cases < 12) {
    const PlanarState start{Vec2(rng.uniform(1.0, 7.0), rng.uniform(1.0, 5.0)),
                            rng.uniform(-kPi, kPi), static_cast<int>(rng.uniformInt(20))};
    if (!coll.poseValid(space.pose(start))) continue;
    ++cases;
    RollGoal goal;
    const double a = rng.uniform(-kPi, kPi);
    goal.xy = start.xy + rng.uniform(0.5, 1.6) * Vec2(std::cos(a), std::sin(a));
    goal.tolerance = 0.25;
    if (cases % 2 == 0) goal.faces = t.takeoffFaceIndices(TensegritySpec());
    const int best = testing::exhaustive(space, start, goal, 7);
    const SearchResult r = referenceSearch(space, bound, start, goal, settings, Termination());
    if (best < 0) {
      EXPECT_TRUE(!r.ok || static_cast<int>(r.states.size()) - 1 > 7) << cases;
      continue;
    }
    ++solved;
    ASSERT_TRUE(r.ok) << cases;
    EXPECT_EQ(static_cast<int>(r.states.size()) - 1, best) << cases;
    EXPECT_TRUE(goal.reached(r.states.back()));
    for (std::size_t i = 1; i < r.states.size(); ++i) {
      PlanarState y;
      ASSERT_TRUE(space.step(r.states[i - 1], r.states[i].face, &y));
      EXPECT_LT((y.xy - r.states[i].xy).norm(), 1e-12);
    }
  }
  EXPECT_GE(solved, 6);
}

TEST(ReferenceSearch, EnclosedGoalExhausts) {
  // A goal inside a ring of boxes: the open list runs dry.
  const WorldSpec spec = testing::ringWorld();
  const world::World w(spec);
  const Tensegrity t(0.8, 45.0);
  const auto lib = PrimitiveLibrary::geometric(t);
  const RollingCollision coll(w, t, kGround, 0.05);
  const RollSpace space(t, lib, coll);
  RollGoal goal;
  goal.xy = Vec2(3, 3);
  goal.tolerance = 0.3;
  SearchOptions settings;
  settings.resolution_m = 0.3;
  settings.resolution_deg = 45;
  const SearchResult r = referenceSearch(
      space, RollBound(t, lib), PlanarState{Vec2(0.8, 0.8), 0.0, 0}, goal, settings, Termination());
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.exhausted);
}

}  // namespace
}  // namespace tensegrone::rolling
