// The flood fill of the ground (rolling/geodesic.hpp): its lower bound never exceeds the ground
// travel of real rolled paths, the reference search guided by it stays optimal against exhaustive
// search, and it proves an enclosed goal without a single expansion.
#include "tensegrone/rolling/geodesic.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rolling_test_worlds.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/rolling/collision.hpp"
#include "tensegrone/rolling/reference_search.hpp"
#include "tensegrone/rolling/rolling_planner.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

world::World clutter() {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(8, 6, 3)};
  Obstacle b;
  b.type = ShapeType::kBox;
  b.center = Vec3(4, 3, 0.5);
  b.size = Vec3(0.6, 2.4, 1.0);
  b.yaw_deg = 20;
  spec.obstacles = {testing::cylinder(3, 4.6, 0.35, 1.5), b, testing::cylinder(5.5, 1.8, 0.3, 1.5)};
  return world::World(spec);
}

/// A random walk of valid rolls (never straight back) from a random valid state.
std::vector<PlanarState> randomWalk(const RollSpace& space, Rng& rng, int rolls) {
  for (;;) {
    PlanarState s{Vec2(rng.uniform(1.0, 7.0), rng.uniform(1.0, 5.0)), rng.uniform(-kPi, kPi),
                  static_cast<int>(rng.uniformInt(20))};
    if (!space.collision().poseValid(space.pose(s))) continue;
    std::vector<PlanarState> walk{s};
    for (int k = 0; k < rolls; ++k) {
      std::vector<PlanarState> options;
      for (const Neighbour& nb : space.tensegrity().neighbours(walk.back().face)) {
        PlanarState y;
        const bool back = walk.size() > 1 && nb.face == walk[walk.size() - 2].face;
        if (!back && space.step(walk.back(), nb.face, &y)) options.push_back(y);
      }
      if (options.empty()) break;
      walk.push_back(options[rng.uniformInt(options.size())]);
    }
    if (walk.size() > 10) return walk;
  }
}

TEST(GeodesicField, LowerBoundNeverAboveTheRolledGroundTravel) {
  const world::World w = clutter();
  const Tensegrity t(0.8, 45.0);
  const auto lib = PrimitiveLibrary::geometric(t);
  const double clearance = 0.05;
  const RollingCollision coll(w, t, kGround, clearance);
  const RollSpace space(t, lib, coll);
  Rng rng(3);
  double largest = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<PlanarState> walk = randomWalk(space, rng, 60);
    const GeodesicField field(w, innerRadius(t) + clearance, t.boundingRadius(), 0.1,
                              walk.back().xy, 0.05);
    double travel = 0.0;  // ground travel from state i to the end
    for (int i = static_cast<int>(walk.size()) - 1; i >= 0; --i) {
      if (i + 1 < static_cast<int>(walk.size())) travel += (walk[i + 1].xy - walk[i].xy).norm();
      ASSERT_TRUE(field.reaches(walk[i].xy)) << trial << " " << i;
      EXPECT_LE(field.lowerBound(walk[i].xy), travel + 1e-9) << trial << " " << i;
      largest = std::max(largest, field.lowerBound(walk[i].xy));
    }
  }
  EXPECT_GT(largest, 1.0);  // the bound is not trivially zero
  // Inside an obstacle nothing reaches the goal.
  const GeodesicField field(w, innerRadius(t) + clearance, t.boundingRadius(), 0.1, Vec2(1, 1),
                            0.3);
  EXPECT_FALSE(field.reaches(Vec2(4, 3)));
  EXPECT_TRUE(field.reaches(Vec2(7, 5)));
}

TEST(GeodesicField, GuidedReferenceSearchOptimalAgainstExhaustive) {
  const world::World w = clutter();
  const Tensegrity t(0.8, 45.0);
  const auto lib = PrimitiveLibrary::geometric(t);
  const RollingCollision coll(w, t, kGround, 0.05);
  const RollSpace space(t, lib, coll);
  const RollBound bound(t, lib);
  SearchOptions settings;
  settings.max_expansions = 8000;
  Rng rng(8);
  int solved = 0;
  for (int cases = 0; cases < 10;) {
    const PlanarState start{Vec2(rng.uniform(2.5, 5.5), rng.uniform(1.0, 5.0)),
                            rng.uniform(-kPi, kPi), static_cast<int>(rng.uniformInt(20))};
    if (!coll.poseValid(space.pose(start))) continue;
    ++cases;
    RollGoal goal;
    // Across the box when possible: the field's bound matters there.
    goal.xy = Vec2(start.xy.x() < 4 ? start.xy.x() + 1.5 : start.xy.x() - 1.5, start.xy.y());
    goal.tolerance = 0.3;
    if (cases % 2 == 0) goal.faces = t.takeoffFaceIndices(TensegritySpec());
    const GeodesicField field(w, innerRadius(t) + 0.05, t.boundingRadius(), 0.1, goal.xy,
                              goal.tolerance);
    const int best = testing::exhaustive(space, start, goal, 8);
    const SearchResult r =
        referenceSearch(space, bound, start, goal, settings, Termination(), {&field, 1.0});
    if (best < 0) {
      EXPECT_TRUE(!r.ok || static_cast<int>(r.states.size()) - 1 > 8) << cases;
      continue;
    }
    ++solved;
    ASSERT_TRUE(r.ok) << cases;
    EXPECT_EQ(static_cast<int>(r.states.size()) - 1, best) << cases;
    EXPECT_TRUE(goal.reached(r.states.back()));
  }
  EXPECT_GE(solved, 4);
}

TEST(GeodesicField, ProvesAnEnclosedGoal) {
  const WorldSpec spec = testing::ringWorld();
  const world::World w(spec);
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 9, 10}, Vec2(0.8, 0.8), 0.0);
  req.goal = Vec2(3, 3);
  req.tolerance = 0.3;
  req.final_faces = t.takeoffFaces(ts);
  for (const RollingMethod planner : {RollingMethod::kSst, RollingMethod::kReference}) {
    RollingSettings settings;
    settings.planner = planner;
    const char* name = planner == RollingMethod::kSst ? "sst" : "reference";
    Rng rng(1);
    const RollResult r = RollingPlanner(w, t, ts, settings).plan(req, rng, Termination());
    EXPECT_FALSE(r.ok()) << name;
    EXPECT_EQ(r.reason, "goal enclosed") << name;
    EXPECT_EQ(r.reference_expansions, 0) << name;
  }
}

// The bounds' sides as obstacles: every valid resting pose near a side (random, exact collision
// model) has its centre in a free cell of the cover keeping the inner radius from the sides, and a
// corridor narrower than twice the margin is closed.
TEST(GeodesicField, BoundsMarginKeepsEveryValidCentreAndClosesANarrowWorld) {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(6, 3, 3)};
  const world::World w(spec);
  const Tensegrity t(0.8, 45.0);
  const double r = innerRadius(t);
  const GeodesicField cover(w, r + 0.05, t.boundingRadius(), 0.1, Vec2(3, 1.5), 0.3, r);
  const RollingCollision collision(w, t, kGround, 0.05);
  Rng rng(11);
  int valid = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec2 p(rng.uniform(0.0, 6.0), rng.uniform(0.0, 0.6));
    const FaceNodes& f = t.faces()[rng.uniformInt(20)];
    if (!collision.poseValid(t.restingPose(kGround, 0.0, f, p, rng.uniform(-kPi, kPi)))) continue;
    ++valid;
    EXPECT_TRUE(cover.reaches(p)) << p.transpose();
  }
  EXPECT_GT(valid, 100);
  EXPECT_FALSE(cover.reaches(Vec2(3, 0.1)));  // no valid centre there: blocked
  const GeodesicField closed(w, r + 0.05, t.boundingRadius(), 0.1, Vec2(3, 1.5), 0.3, 1.6);
  EXPECT_FALSE(closed.reaches(Vec2(2, 1.5)));  // 3 m wide, 1.6 m from both sides: nothing free
  const GeodesicField open(w, r + 0.05, t.boundingRadius(), 0.1, Vec2(3, 1.5), 0.3, 1.3);
  EXPECT_TRUE(open.reaches(Vec2(2, 1.5)));
}

}  // namespace
}  // namespace tensegrone::rolling
