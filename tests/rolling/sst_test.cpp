// Stage 1 (SST over primitives, Alg. 7-9) on its own: paths into the region made of valid library
// rolls, never shorter than the exhaustive bound on rolls, Alg. 9's anytime rule, its budgets.
#include "tensegrone/rolling/detail/sst.hpp"

#include <gtest/gtest.h>

#include "rolled_paths.hpp"
#include "rolling_test_worlds.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

using testing::cylinder;
using testing::Leg;

WorldSpec twoPosts() {
  return testing::postsWorld(Vec3(10, 6, 3), {cylinder(4, 3.2, 0.4), cylinder(6.5, 2.5, 0.4)});
}

TEST(Sst, PathsIntoTheRegionAreValidRollsAndNeverBeatTheBound) {
  const Leg leg(twoPosts());
  const PlanarState start = leg.resting(Vec2(1.5, 3));
  RollGoal region;
  region.xy = Vec2(8.5, 3);
  region.tolerance = 0.5;
  Rng rng(11);
  const SstResult r =
      sst(leg.space, start, region, {}, leg.w.bounds(), SstOptions(), rng, Termination());
  ASSERT_TRUE(r.ok);
  ASSERT_FALSE(r.paths.empty());
  EXPECT_LE(r.paths.size(), 8u);
  EXPECT_EQ(r.stopped_by, StopReason::kBudget);
  EXPECT_GE(r.tree_size, 2);
  // RollBound is exhaustive over all sequences of <= 7 rolls: no path can cover the gap faster.
  const int fewest = leg.bound.rolls((region.xy - start.xy).norm() - region.tolerance);
  for (std::size_t i = 0; i < r.paths.size(); ++i) {
    const RolledPath& p = r.paths[i];
    EXPECT_EQ(p.states[0].xy, start.xy);
    EXPECT_EQ(p.states[0].face, start.face);
    testing::expectValidPath(leg.space, p, false);
    EXPECT_TRUE(region.reached(p.states.back())) << i;
    EXPECT_GE(p.rolls(), fewest) << i;
    if (i > 0) {
      EXPECT_LE(r.paths[i - 1].rolls(), p.rolls()) << "cheapest first";
    }
  }
  // Same seed, same tree.
  Rng again(11);
  const SstResult r2 =
      sst(leg.space, start, region, {}, leg.w.bounds(), SstOptions(), again, Termination());
  ASSERT_EQ(r2.paths.size(), r.paths.size());
  EXPECT_EQ(r2.iterations, r.iterations);
  for (std::size_t i = 0; i < r.paths.size(); ++i)
    EXPECT_EQ(r2.paths[i].states.back().xy, r.paths[i].states.back().xy);
}

// Alg. 9 is anytime: after the first node in the region, refine_iterations more iterations. With
// the same seed the tree is the same up to the first solution, so refining never costs rolls.
TEST(Sst, RefinementRunsItsIterationsAndNeverLengthensThePath) {
  const Leg leg(twoPosts());
  const PlanarState start = leg.resting(Vec2(1.5, 3));
  RollGoal region;
  region.xy = Vec2(8.5, 3);
  SstOptions first;
  first.refine_iterations = 0;
  Rng rng(2);
  const SstResult once = sst(leg.space, start, region, {}, leg.w.bounds(), first, rng, {});
  ASSERT_TRUE(once.ok);
  SstOptions refined = first;
  refined.refine_iterations = 150;
  Rng rng2(2);
  const SstResult more = sst(leg.space, start, region, {}, leg.w.bounds(), refined, rng2, {});
  ASSERT_TRUE(more.ok);
  EXPECT_EQ(more.iterations, std::min(first.iterations, once.iterations + 150));
  EXPECT_LE(more.paths[0].rolls(), once.paths[0].rolls());
  EXPECT_GE(more.paths.size(), once.paths.size());
}

TEST(Sst, StartInTheRegionAndBudgets) {
  const Leg leg(twoPosts());
  const PlanarState start = leg.resting(Vec2(1.5, 3));
  RollGoal here;
  here.xy = start.xy;
  Rng rng(1);
  SstOptions none;
  none.iterations = 0;
  const SstResult at = sst(leg.space, start, here, {}, leg.w.bounds(), none, rng, {});
  ASSERT_TRUE(at.ok);  // the root itself is in the region
  EXPECT_EQ(at.paths[0].rolls(), 0);

  // A goal inside a closed ring: every iteration is spent, no path.
  const Leg ring(testing::ringWorld());
  const PlanarState outside = ring.resting(Vec2(0.8, 0.8));
  RollGoal inside;
  inside.xy = Vec2(3, 3);
  inside.tolerance = 0.3;
  SstOptions few;
  few.iterations = 200;
  const SstResult enclosed = sst(ring.space, outside, inside, {}, ring.w.bounds(), few, rng, {});
  EXPECT_FALSE(enclosed.ok);
  EXPECT_EQ(enclosed.iterations, 200);
  EXPECT_EQ(enclosed.stopped_by, StopReason::kBudget);

  // An expired clock stops it before the first iteration.
  const SstResult late =
      sst(leg.space, start, inside, {}, leg.w.bounds(), SstOptions(), rng, testing::expired());
  EXPECT_FALSE(late.ok);
  EXPECT_EQ(late.iterations, 0);
  EXPECT_EQ(late.stopped_by, StopReason::kDeadline);
}

}  // namespace
}  // namespace tensegrone::rolling
