// Each stage of the rolling planner (stages.hpp) on its own on small worlds: what it is handed,
// what it ends on, and that each fallback solves what the stage before it leaves.
#include "tensegrone/rolling/detail/stages.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rolled_paths.hpp"
#include "rolling_test_worlds.hpp"

namespace tensegrone::rolling {
namespace {

using testing::Leg;

bool onAGoalFace(const RollGoal& goal, const PlanarState& s) {
  return std::binary_search(goal.faces.begin(), goal.faces.end(), s.face);
}

/// Crosses the post wall of gapWorld (x = 6) through its gap (y in 8.2..10.2).
bool throughTheGap(const RolledPath& p) {
  for (std::size_t i = 1; i < p.states.size(); ++i) {
    const Vec2 a = p.states[i - 1].xy, b = p.states[i].xy;
    if ((a.x() - 6.0) * (b.x() - 6.0) <= 0.0) {
      const double y = a.y() + (b.y() - a.y()) * (6.0 - a.x()) / (b.x() - a.x() + 1e-300);
      if (y < 8.2 || y > 10.2) return false;
    }
  }
  return true;
}

TEST(Stages, OptionsAreTheSettingsNumbers) {
  RollingSettings s;
  s.sst_iterations = 123;
  s.delta_e = 0.33;
  s.stage2_iterations = 77;
  s.shortcut_resolution_m = 0.07;
  s.fallback_weight = 0.5;
  s.guide_fallback_spacing = 3.0;
  const StageOptions o = stageOptions(s);
  EXPECT_EQ(o.stage1.iterations, 123);
  EXPECT_EQ(o.stage1.delta_e, 0.33);
  EXPECT_EQ(o.stage1.refine_iterations, s.sst_refine_iterations);
  EXPECT_EQ(o.stage2.iterations, 77);
  EXPECT_EQ(o.stage2.random, s.stage2_random);
  // The takeoff fallback has its own numbers: 0.05 m x 5 deg, 10 x stage 2's iterations.
  EXPECT_EQ(o.takeoff_fallback.resolution_m, 0.05);
  EXPECT_EQ(o.takeoff_fallback.resolution_deg, 5.0);
  EXPECT_EQ(o.takeoff_fallback.max_expansions, 770);
  // The guide windows and the post-pass search at the shortcut's resolution.
  EXPECT_EQ(o.guide_windows.search.resolution_m, 0.07);
  EXPECT_EQ(o.shortcut.search.resolution_m, 0.07);
  EXPECT_EQ(o.guide_windows.spacing, 3.0);
  EXPECT_EQ(o.guide_windows.max_skips, 2);
  EXPECT_GT(o.last_resort.weight, 1.0);  // never the exact search
  EXPECT_EQ(o.reference.max_expansions, s.reference_max_expansions);
}

TEST(Stages, Stage1AimsAtTheRegionWhenAFaceIsRequired) {
  RollGoal goal;
  goal.xy = Vec2(4, 5);
  goal.tolerance = 0.3;
  const RollGoal any = stage1Region(goal, 1.5);
  EXPECT_EQ(any.tolerance, 0.3);
  goal.faces = {2, 7};
  const RollGoal region = stage1Region(goal, 1.5);
  EXPECT_EQ(region.xy, goal.xy);
  EXPECT_EQ(region.tolerance, 1.5);
  EXPECT_TRUE(region.faces.empty());
  EXPECT_EQ(stage1Region(goal, 0.1).tolerance, 0.3);
}

// Stage 1 with two iterations does not cross the wall; the guide windows (1a) along a guide
// through the gap do, and so does the last resort (1b) without any guide.
TEST(Stages, FallbacksSolveWhatStage1Leaves) {
  const Leg leg(testing::gapWorld());
  const PlanarState start = leg.resting(Vec2(3, 4), 0.0, {0, 9, 10});
  const RollGoal goal = leg.onTakeoffFace(Vec2(9, 4));
  const StageOptions o = stageOptions(RollingSettings());
  const StageContext c{leg.space, leg.bound, goal, Termination()};
  SstOptions short_sst = o.stage1;
  short_sst.iterations = 2;
  Rng rng(5);
  const std::vector<Vec2> guide{start.xy, Vec2(5.0, 9.2), Vec2(7.0, 9.2), goal.xy};
  const SstResult s1 = sst(leg.space, start, stage1Region(goal, o.stage2_radius), guide,
                           leg.w.bounds(), short_sst, rng, Termination());
  ASSERT_FALSE(s1.ok);
  ASSERT_EQ(s1.stopped_by, StopReason::kBudget);

  const StageOutcome windows = guideWindows(c, start, guide, o.guide_windows);
  EXPECT_TRUE(windows.ran);
  ASSERT_TRUE(windows.ok);
  EXPECT_GT(windows.expansions, 0);
  EXPECT_EQ(windows.path.states[0].xy, start.xy);
  testing::expectValidPath(leg.space, windows.path);
  EXPECT_TRUE(goal.reached(windows.path.states.back()));
  EXPECT_TRUE(throughTheGap(windows.path));
  // Not run along the straight segment, nor with spacing 0.
  EXPECT_FALSE(guideWindows(c, start, {start.xy, goal.xy}, o.guide_windows).ran);
  GuideWindowOptions off = o.guide_windows;
  off.spacing = 0.0;
  EXPECT_FALSE(guideWindows(c, start, guide, off).ran);

  LegFields fields(leg.w, leg.t, leg.ts.clearance, kGround, o.geodesic_cell, goal);
  const StageOutcome last = lastResort(c, start, &fields, o.last_resort);
  EXPECT_TRUE(last.ran);
  ASSERT_TRUE(last.ok);
  EXPECT_FALSE(last.enclosed);
  testing::expectValidPath(leg.space, last.path);
  EXPECT_TRUE(goal.reached(last.path.states.back()));
  EXPECT_TRUE(throughTheGap(last.path));
  // The post-pass keeps it valid and never lengthens it.
  StageOutcome shorter = last;
  shortenPath(c, o.shortcut, o.improve, &shorter);
  EXPECT_LE(shorter.path.rolls(), last.path.rolls());
  EXPECT_GE(shorter.expansions, last.expansions);
  testing::expectValidPath(leg.space, shorter.path);
  EXPECT_TRUE(goal.reached(shorter.path.states.back()));
  // Off, or past the deadline: it does not run.
  LastResortOptions none = o.last_resort;
  none.search.max_expansions = 0;
  EXPECT_FALSE(lastResort(c, start, &fields, none).ran);
  const StageContext late{leg.space, leg.bound, goal, testing::expired()};
  EXPECT_FALSE(lastResort(late, start, &fields, o.last_resort).ran);
}

/// Where the polyline crosses x = 6 (the wall of twoGapWorld), or NaN when it does not.
double crossingY(const std::vector<Vec2>& p) {
  for (std::size_t i = 1; i < p.size(); ++i)
    if ((p[i - 1].x() - 6.0) * (p[i].x() - 6.0) <= 0.0)
      return p[i - 1].y() +
             (p[i].y() - p[i - 1].y()) * (6.0 - p[i - 1].x()) / (p[i].x() - p[i - 1].x() + 1e-300);
  return std::nan("");
}

// A request guide through the far gap (~15.6 m where ~6.3 m do) gives way to the body's geodesic
// path through the near gap; one through the near gap, or the ratio 0, keeps the request's.
TEST(Stages, Stage1GuideReplacesADetourByTheGeodesic) {
  const Leg leg(testing::twoGapWorld());
  const PlanarState start = leg.resting(Vec2(3, 4));
  const RollGoal goal = leg.onTakeoffFace(Vec2(9, 4));
  LegFields fields(leg.w, leg.t, leg.ts.clearance, kGround, 0.1, goal);
  const std::vector<Vec3> far{Vec3(5, 10.8, 0), Vec3(7, 10.8, 0)};
  const std::vector<Vec2> g = stage1Guide(start, 0.0, far, goal, &fields, 0.9);
  ASSERT_GE(g.size(), 2u);
  EXPECT_EQ(g.front(), start.xy);
  EXPECT_EQ(g.back(), goal.xy);
  const double y = crossingY(g);
  EXPECT_GT(y, 3.2);
  EXPECT_LT(y, 5.6);
  // Ratio 0 (off) or no fields: the request's guide, as given.
  for (const std::vector<Vec2>& kept : {stage1Guide(start, 0.0, far, goal, &fields, 0.0),
                                        stage1Guide(start, 0.0, far, goal, nullptr, 0.9)}) {
    ASSERT_EQ(kept.size(), 4u);
    EXPECT_EQ(kept[1], Vec2(5, 10.8));
  }
  // A guide within the ratio of the straight segment is kept without building anything.
  const std::vector<Vec3> near{Vec3(6, 4.4, 0)};
  const std::vector<Vec2> k = stage1Guide(start, 0.0, near, goal, &fields, 0.9);
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k[1], Vec2(6, 4.4));
}

TEST(Stages, LastResortProvesAnEnclosedGoalAtOnce) {
  const Leg ring(testing::ringWorld());
  const RollGoal goal = ring.onTakeoffFace(Vec2(3, 3), 0.3);
  const StageContext c{ring.space, ring.bound, goal, Termination()};
  LegFields fields(ring.w, ring.t, ring.ts.clearance, kGround, 0.1, goal);
  const StageOutcome r =
      lastResort(c, ring.resting(Vec2(0.8, 0.8)), &fields, stageOptions({}).last_resort);
  EXPECT_TRUE(r.enclosed);
  EXPECT_FALSE(r.ran);
  EXPECT_EQ(r.expansions, 0);
  // The exact search alone decides the same: the cover field prunes every successor.
  const StageOutcome ref = referenceStage(c, ring.resting(Vec2(0.8, 0.8)), &fields, {});
  EXPECT_FALSE(ref.ok);
  EXPECT_TRUE(ref.exhausted);
}

// Stage 2 from a stage-1 path that ends near the goal (not on a takeoff face): it ends on one,
// and the joined path starts with stage 1's; its fallback (2a) from the same end does too, in no
// fewer rolls than the exhaustive optimum from that end.
TEST(Stages, Stage2AndItsFallbackEndOnATakeoffFace) {
  const Leg leg(testing::postsWorld(Vec3(8, 6, 3), {testing::cylinder(5.6, 3.9, 0.3)}));
  const RollGoal goal = leg.onTakeoffFace(Vec2(5.0, 3.0), 0.4);
  const StageContext c{leg.space, leg.bound, goal, Termination()};
  // A stage-1 path: three exact rolls from (3, 3).
  RolledPath end;
  end.states.push_back(leg.resting(Vec2(3.0, 3.0), 0.4));
  for (int k = 0; k < 3; ++k) {
    const int from = end.states.back().face;
    for (const Neighbour& nb : leg.t.neighbours(from)) {
      PlanarState next;
      if (leg.space.step(end.states.back(), nb.face, &next) &&
          next.xy.x() > end.states.back().xy.x()) {
        end.states.push_back(next);
        end.primitives.push_back(toString(leg.t.findRoll(from, nb.face)->kind));
        break;
      }
    }
  }
  ASSERT_EQ(end.rolls(), 3);
  ASSERT_FALSE(goal.reached(end.states.back()));
  const StageOptions o = stageOptions(RollingSettings());

  Rng rng(9);
  const StageOutcome s2 = takeoffStage(c, {end}, o.stage2, rng);
  ASSERT_TRUE(s2.ok);
  EXPECT_GT(s2.iterations, 0);
  ASSERT_GT(s2.path.rolls(), end.rolls());
  for (int i = 0; i <= end.rolls(); ++i) EXPECT_EQ(s2.path.states[i].xy, end.states[i].xy) << i;
  testing::expectValidPath(leg.space, s2.path, false);
  EXPECT_TRUE(goal.reached(s2.path.states.back()));
  EXPECT_TRUE(onAGoalFace(goal, s2.path.states.back()));

  const StageOutcome fb = takeoffFallback(c, end, o.takeoff_fallback);
  ASSERT_TRUE(fb.ok);
  EXPECT_GT(fb.expansions, 0);
  for (int i = 0; i <= end.rolls(); ++i) EXPECT_EQ(fb.path.states[i].xy, end.states[i].xy) << i;
  testing::expectValidPath(leg.space, fb.path);
  EXPECT_TRUE(onAGoalFace(goal, fb.path.states.back()));
  const int best = testing::exhaustive(leg.space, end.states.back(), goal, 6);
  EXPECT_GE(fb.path.rolls() - end.rolls(), best < 0 ? 7 : best);  // none of <= 6 rolls

  // Stage 2 with no iterations leaves it; the fallback does not need them.
  TakeoffOptions none = o.stage2;
  none.iterations = 0;
  const StageOutcome left = takeoffStage(c, {end}, none, rng);
  EXPECT_FALSE(left.ok);
  EXPECT_EQ(left.stopped_by, StopReason::kBudget);
}

}  // namespace
}  // namespace tensegrone::rolling
