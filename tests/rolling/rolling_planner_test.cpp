// The two-stage rolling planner end to end: legs that end on a takeoff face, next to obstacles,
// deterministic per seed, every step an exact valid roll.
#include "tensegrone/rolling/rolling_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "rolling_test_worlds.hpp"
#include "tensegrone/rolling/collision.hpp"
#include "tensegrone/rolling/reference_search.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

using testing::cylinder;

/// Every step is one exact roll onto an adjacent face about the fixed shared edge, clear and
/// supported.
void expectValidSteps(const world::World& w, const Tensegrity& t, const RollResult& r,
                      double clearance) {
  const RollingCollision c(w, t, r.steps[0].pose.surface, clearance);
  ASSERT_EQ(r.steps[0].primitive, "start");
  EXPECT_EQ(static_cast<int>(r.steps.size()) - 1, r.rolls);
  double length = 0.0;
  for (std::size_t i = 1; i < r.steps.size(); ++i) {
    const Pose& a = r.steps[i - 1].pose;
    const Pose& b = r.steps[i].pose;
    const int to = t.faceIndex(b.face);
    ASSERT_NE(t.findRoll(t.faceIndex(a.face), to), nullptr) << i;
    const Pose exact = t.roll(a, to);
    EXPECT_LT((exact.center - b.center).norm(), 1e-9) << i;
    EXPECT_LT(exact.rotation.angularDistance(b.rotation), 1e-9) << i;
    EXPECT_TRUE(c.rollValid(a, to)) << i;
    length += (b.center - a.center).head<2>().norm();
  }
  EXPECT_NEAR(length, r.length_m, 1e-9);
}

TEST(RollingPlanner, TwentyMetreLegEndsOnATakeoffFace) {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(30, 10, 4)};
  spec.obstacles = {cylinder(8, 5, 0.6), cylinder(14, 4, 0.8), cylinder(19, 6.5, 0.5)};
  const world::World w(spec);
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  const RollingPlanner planner(w, t, ts, RollingSettings());
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 4, 8}, Vec2(2, 5), 0.0);
  req.goal = Vec2(22, 5);
  req.tolerance = 0.5;
  req.final_faces = t.takeoffFaces(ts);
  Rng rng(1);
  const RollResult r = planner.plan(req, rng, Termination());
  ASSERT_TRUE(r.ok()) << r.reason;
  expectValidSteps(w, t, r, ts.clearance);
  const Pose& end = r.steps.back().pose;
  EXPECT_LE((end.center.head<2>() - req.goal).norm(), req.tolerance);
  EXPECT_TRUE(end.face == (FaceNodes{0, 9, 10}) || end.face == (FaceNodes{7, 9, 11}));
  // Not far above the bound geodesic / (0.2934 L) (the obstacles lengthen the way a little).
  EXPECT_LE(r.rolls, 1.5 * (20.0 - 0.5) / (0.2934 * 0.8)) << r.rolls;
  // Same seed, same plan.
  Rng rng2(1);
  const RollResult again = planner.plan(req, rng2, Termination());
  ASSERT_EQ(again.steps.size(), r.steps.size());
  for (std::size_t i = 0; i < r.steps.size(); ++i)
    EXPECT_EQ(again.steps[i].pose.center, r.steps[i].pose.center);
}

TEST(RollingPlanner, StatusSaysSolvedTimedOutOrWhyNot) {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(30, 10, 4)};
  const world::World w(spec);
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  const RollingPlanner planner(w, t, ts, RollingSettings());
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 4, 8}, Vec2(2, 5), 0.0);
  req.goal = Vec2(22, 5);
  Rng rng(1);
  const RollResult solved = planner.plan(req, rng, Termination());
  EXPECT_EQ(solved.status, PlannerStatus::kExactSolution);
  EXPECT_TRUE(solved.reason.empty());
  // A raised stop flag: a timeout that names its stop, with no reason text of its own.
  const std::atomic<bool> stop{true};
  Rng again(1);
  const RollResult stopped = planner.plan(req, again, Termination().withStopFlag(&stop));
  EXPECT_EQ(stopped.status, PlannerStatus::kTimeout);
  EXPECT_EQ(stopped.stopped_by, StopReason::kStopRequested);
  EXPECT_FALSE(stopped.ok());
  EXPECT_TRUE(stopped.reason.empty()) << stopped.reason;
  // A start pose inside a post: no solution, and why.
  spec.obstacles = {cylinder(2, 5, 0.6)};
  const world::World posted(spec);
  const RollResult invalid =
      RollingPlanner(posted, t, ts, RollingSettings()).plan(req, again, Termination());
  EXPECT_EQ(invalid.status, PlannerStatus::kNoSolution);
  EXPECT_EQ(invalid.reason, "start pose is not valid");
}

//   (Fig. 12b) obstacles right next to the end point:   o o
//                                                   start  * o
//                                                          o o
TEST(RollingPlanner, TakeoffFaceNextToObstaclesAtTheEnd) {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(12, 8, 4)};
  spec.obstacles = {cylinder(9.0, 5.2, 0.4), cylinder(10.3, 4.0, 0.4), cylinder(9.0, 2.8, 0.4),
                    cylinder(7.9, 5.5, 0.3), cylinder(7.9, 2.5, 0.3)};
  const world::World w(spec);
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  const RollingPlanner planner(w, t, ts, RollingSettings());
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 4, 8}, Vec2(2, 4), 1.0);
  req.goal = Vec2(9.0, 4.0);
  req.tolerance = 0.4;
  req.final_faces = t.takeoffFaces(ts);
  int ok = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(seed);
    const RollResult r = planner.plan(req, rng, Termination());
    if (!r.ok()) continue;
    ++ok;
    expectValidSteps(w, t, r, ts.clearance);
    EXPECT_LE((r.steps.back().pose.center.head<2>() - req.goal).norm(), req.tolerance);
    EXPECT_GE(t.faceIndex(r.steps.back().pose.face), 0);
    EXPECT_TRUE(r.steps.back().pose.face == (FaceNodes{0, 9, 10}) ||
                r.steps.back().pose.face == (FaceNodes{7, 9, 11}));
  }
  EXPECT_EQ(ok, 5);
}

TEST(RollingPlanner, EnclosedGoalAndReferenceByName) {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(10, 10, 4)};
  for (int i = 0; i < 12; ++i) {  // a tight ring of posts around (7, 7)
    const double a = 2.0 * kPi * i / 12;
    spec.obstacles.push_back(cylinder(7 + 1.0 * std::cos(a), 7 + 1.0 * std::sin(a), 0.3));
  }
  const world::World w(spec);
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  RollingSettings settings;
  settings.sst_iterations = 600;
  const RollingPlanner planner(w, t, ts, settings);
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 4, 8}, Vec2(2, 2), 0.0);
  req.goal = Vec2(7, 7);
  req.tolerance = 0.3;
  Rng rng(3);
  const RollResult r = planner.plan(req, rng, Termination());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason, "goal enclosed");

  // The reference search by name: a short open leg, optimal in rolls, and SST within 1.3x of it.
  settings.planner = RollingMethod::kReference;
  const RollingPlanner reference(w, t, ts, settings);
  req.goal = Vec2(3.5, 2.5);
  req.final_faces = t.takeoffFaces(ts);
  const RollResult ref = reference.plan(req, rng, Termination());
  ASSERT_TRUE(ref.ok()) << ref.reason;
  expectValidSteps(w, t, ref, ts.clearance);
  Rng rng2(4);
  const RollResult s = planner.plan(req, rng2, Termination());
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_GE(s.rolls, ref.rolls);
  EXPECT_LE(s.rolls, ref.rolls * 1.3 + 2);
}

// A wall of posts across the leg with one gap off the straight line: with a stage 1 too short to
// get through, the windowed search along the guide (which goes through the gap) still plans the
// leg; without the fallback, or with a guide that ignores the gap, the plan fails.
TEST(RollingPlanner, GuideFallbackThroughAGap) {
  const world::World w(testing::gapWorld());
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  RollingSettings settings;
  settings.sst_iterations = 2;
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 9, 10}, Vec2(3, 4), 0.0);
  req.goal = Vec2(9, 4);
  req.final_faces = t.takeoffFaces(ts);
  req.guide = {Vec3(5.0, 9.2, 0), Vec3(7.0, 9.2, 0)};
  Rng rng(5);
  const RollResult r = RollingPlanner(w, t, ts, settings).plan(req, rng, Termination());
  ASSERT_TRUE(r.ok()) << r.reason;
  expectValidSteps(w, t, r, ts.clearance);
  const Pose& end = r.steps.back().pose;
  EXPECT_LE((end.center.head<2>() - req.goal).norm(), req.tolerance);
  EXPECT_TRUE(end.face == (FaceNodes{0, 9, 10}) || end.face == (FaceNodes{7, 9, 11}));
  bool through_gap = false;
  for (const RolledStep& st : r.steps)
    through_gap = through_gap || (std::abs(st.pose.center.x() - 6.0) < 0.3 &&
                                  std::abs(st.pose.center.y() - 9.2) < 1.2);
  EXPECT_TRUE(through_gap);

  // Without a guide: the geodesic guide (or the last-resort search) finds the gap too ...
  RollRequest straight = req;
  straight.guide.clear();
  const RollResult own = RollingPlanner(w, t, ts, settings).plan(straight, rng, Termination());
  ASSERT_TRUE(own.ok()) << own.reason;
  expectValidSteps(w, t, own, ts.clearance);
  // ... and with none of the additions, SST's two iterations do not.
  settings.geodesic_guide = false;
  settings.fallback_max_expansions = 0;
  EXPECT_FALSE(RollingPlanner(w, t, ts, settings).plan(straight, rng, Termination()).ok());
  settings.guide_fallback_spacing = 0.0;
  const RollResult off = RollingPlanner(w, t, ts, settings).plan(req, rng, Termination());
  EXPECT_FALSE(off.ok());
  EXPECT_EQ(off.reason, "goal enclosed");
}

// A guide through a far gap (the roadmap's cheapest may go round the way): the plan takes the near
// gap, within 1.3 x the fewest rolls the straight line allows; with the replacement off it
// follows the guide through the far gap.
TEST(RollingPlanner, LeavesADetouringGuideForTheGeodesic) {
  const world::World w(testing::twoGapWorld());
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 4, 8}, Vec2(3, 4), 0.0);
  req.goal = Vec2(9, 4);
  req.guide = {Vec3(5.0, 10.8, 0), Vec3(7.0, 10.8, 0)};
  const RollBound bound(t, PrimitiveLibrary::geometric(t));
  const int fewest = bound.rolls((req.goal - req.start.center.head<2>()).norm() - req.tolerance);
  const auto maxY = [](const RollResult& r) {
    double y = 0.0;
    for (const RolledStep& st : r.steps) y = std::max(y, st.pose.center.y());
    return y;
  };
  Rng rng(5);
  const RollResult r = RollingPlanner(w, t, ts, RollingSettings()).plan(req, rng, Termination());
  ASSERT_TRUE(r.ok()) << r.reason;
  expectValidSteps(w, t, r, ts.clearance);
  EXPECT_LE((r.steps.back().pose.center.head<2>() - req.goal).norm(), req.tolerance);
  EXPECT_LT(maxY(r), 6.5);
  EXPECT_LE(r.rolls, 1.3 * fewest);
  RollingSettings follow;
  follow.geodesic_guide = false;
  Rng rng2(5);
  const RollResult f = RollingPlanner(w, t, ts, follow).plan(req, rng2, Termination());
  ASSERT_TRUE(f.ok()) << f.reason;
  EXPECT_GT(maxY(f), 9.0);
  EXPECT_GT(f.rolls, r.rolls);
}

TEST(RollingPlanner, LastResortThroughAGapWithoutGuide) {
  const world::World w(testing::gapWorld());
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  RollingSettings settings;
  settings.sst_iterations = 2;
  settings.geodesic_guide = false;
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 9, 10}, Vec2(3, 4), 0.0);
  req.goal = Vec2(9, 4);
  req.final_faces = t.takeoffFaces(ts);
  Rng rng(5);
  const RollResult r = RollingPlanner(w, t, ts, settings).plan(req, rng, Termination());
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_TRUE(r.fallback_used);
  expectValidSteps(w, t, r, ts.clearance);
  const Pose& end = r.steps.back().pose;
  EXPECT_LE((end.center.head<2>() - req.goal).norm(), req.tolerance);
  EXPECT_TRUE(end.face == (FaceNodes{0, 9, 10}) || end.face == (FaceNodes{7, 9, 11}));
  // Same seed, same plan.
  Rng again(5);
  const RollResult r2 = RollingPlanner(w, t, ts, settings).plan(req, again, Termination());
  ASSERT_EQ(r2.steps.size(), r.steps.size());
  for (std::size_t i = 0; i < r.steps.size(); ++i)
    EXPECT_EQ(r2.steps[i].pose.center, r.steps[i].pose.center);
}

// The library of a damaged body (PrimitiveLibrary::withoutRolls): stage 1 plans with its controls,
// and the exact searches of the fallbacks (1a, 1b; 2a and the post-pass search alike) step roll by
// roll: none may use a removed roll. The removed rolls are ones the intact body's plan uses (so
// they matter).
TEST(RollingPlanner, NoStageUsesARemovedRoll) {
  const world::World w(testing::gapWorld());
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  RollRequest req;
  req.start = t.restingPose(kGround, 0.0, {0, 9, 10}, Vec2(3, 4), 0.0);
  req.goal = Vec2(9, 4);
  req.final_faces = t.takeoffFaces(ts);
  auto rollsOf = [&t](const RollResult& r) {
    std::vector<std::pair<int, int>> out;
    for (std::size_t i = 1; i < r.steps.size(); ++i)
      out.emplace_back(t.faceIndex(r.steps[i - 1].pose.face), t.faceIndex(r.steps[i].pose.face));
    return out;
  };
  RollingSettings last_resort, windows;
  last_resort.sst_iterations = windows.sst_iterations = 2;
  last_resort.geodesic_guide = false;   // stage 1 fails: the last resort plans (1b)
  windows.fallback_max_expansions = 0;  // the guide windows plan (1a)
  const PrimitiveLibrary full = PrimitiveLibrary::geometric(t);
  const RollingSettings all[] = {last_resort, windows};
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    const RollingSettings& settings = all[i];
    RollRequest q = req;
    if (i == 1) q.guide = {Vec3(5.0, 9.2, 0), Vec3(7.0, 9.2, 0)};
    Rng rng(5);
    const RollResult intact = RollingPlanner(w, t, ts, settings, full).plan(q, rng, Termination());
    ASSERT_TRUE(intact.ok()) << intact.reason;
    std::vector<std::pair<int, int>> lost = rollsOf(intact);
    lost.resize(std::min<std::size_t>(lost.size(), 3));
    const RollingPlanner damaged(w, t, ts, settings, full.withoutRolls(lost));
    Rng again(5);
    const RollResult r = damaged.plan(q, again, Termination());
    ASSERT_TRUE(r.ok()) << r.reason;
    if (i == 0) {
      EXPECT_TRUE(r.fallback_used);
    }
    expectValidSteps(w, t, r, ts.clearance);
    for (const auto& roll : rollsOf(r))
      EXPECT_EQ(std::count(lost.begin(), lost.end(), roll), 0)
          << roll.first << "->" << roll.second << " was removed";
  }
}

}  // namespace
}  // namespace tensegrone::rolling
