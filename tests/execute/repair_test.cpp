// The executive's leg repair: on a damaged body the rolls it lost are out of every search of the
// rolling planner (stage 1's controls and the fallbacks' roll-by-roll searches), so a repair is
// found around them and never commands one; a local repair rejoins the old plan a few rolls ahead
// with real rolls; repairs keep the execution margin; the check of a roll from the measured pose.
#include "tensegrone/execute/detail/repair.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tensegrone/io/primitives_json.hpp"
#include "tensegrone/rolling/collision.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::execute::detail {
namespace {

// A command for every directed roll (the repairer reads only which rolls have one).
GaitTable everyRoll(const Tensegrity& body) {
  GaitTable g;
  for (const Roll& r : body.rolls()) {
    GaitRoll c;
    c.from = sortedFace(body.faces()[r.from]);
    c.to = sortedFace(body.faces()[r.to]);
    c.cables = {0};
    c.rest_change_m = {-0.1};
    c.verified = true;
    g.rolls.push_back(c);
  }
  return g;
}

TEST(Repairer, ALegRepairNeverCommandsALostRoll) {
  Scenario sc;
  sc.world.bounds = Aabb{Vec3(-1, -1, 0), Vec3(9, 9, 5)};
  sc.robot.tensegrity.rod_length = 0.8;
  sc.planner.rolling.sst_iterations = 2;  // stage 1 gives up: the fallbacks plan
  const Tensegrity body(sc.robot.tensegrity);
  const GaitTable gait = everyRoll(body);
  LegRequest q;
  q.start = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(1, 1), 0.3);
  q.goal = Vec2(6, 5);
  q.tolerance = 0.3;
  Repairer intact(sc, gait, 1, false);
  const Repair first = intact.leg(q, 0.0);
  ASSERT_TRUE(first.ok) << first.change;
  // Lose the first three rolls the intact body's repair makes.
  std::vector<RollKey> lost;
  for (std::size_t k = 1; k < first.steps.size() && lost.size() < 3; ++k)
    lost.push_back({first.steps[k - 1].face, first.steps[k].face});
  Repairer damaged(sc, gait, 1, false);
  for (const RollKey& k : lost) damaged.loseRoll(k);
  const Repair r = damaged.leg(q, 0.0);
  ASSERT_TRUE(r.ok) << r.change;
  ASSERT_GE(r.steps.size(), 2u);
  EXPECT_LE((r.steps.back().center.head<2>() - q.goal).norm(), q.tolerance + 1e-9);
  for (std::size_t k = 1; k < r.steps.size(); ++k) {
    const RollKey roll{r.steps[k - 1].face, r.steps[k].face};
    EXPECT_EQ(std::count(lost.begin(), lost.end(), roll), 0)
        << faceText(roll.first) << "->" << faceText(roll.second) << " was lost";
  }
}

Scenario openFloor() {
  Scenario sc;
  sc.world.bounds = Aabb{Vec3(-1, -1, 0), Vec3(9, 9, 5)};
  sc.robot.tensegrity.rod_length = 0.8;
  return sc;
}

// A rolling mission on the open floor, from (1, 1) on (0, 4, 10) to (6, 5), no flight, and the
// intact body's plan of it.
struct RollingMission {
  Scenario sc;
  GaitTable gait;
  Pose start;
  Repair first;
};

RollingMission rollingMission() {
  RollingMission m;
  m.sc = openFloor();
  m.sc.robot.can_fly = false;
  m.sc.goal.position = Vec3(6, 5, 0);
  m.sc.goal.tolerance = 0.3;
  const Tensegrity body(m.sc.robot.tensegrity);
  m.gait = everyRoll(body);
  m.start = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(1, 1), 0.3);
  Repairer intact(m.sc, m.gait, 1, false);
  m.first = intact.mission(m.start, 0.0);
  return m;
}

// The mission repair plans around the lost rolls too: the joint planner's library lists them as
// lost. Without that its plan (the same seed, the same plan) would come back with a lost roll.
TEST(Repairer, AMissionRepairPlansAroundTheLostRolls) {
  const RollingMission mission = rollingMission();
  const Scenario& sc = mission.sc;
  const GaitTable& gait = mission.gait;
  const Pose& start = mission.start;
  const Repair& first = mission.first;
  ASSERT_TRUE(first.ok) << first.change;
  const auto& steps = first.segments.front().roll().steps;
  std::vector<RollKey> lost;
  for (std::size_t k = 1; k < steps.size() && lost.size() < 3; ++k)
    lost.push_back({steps[k - 1].face, steps[k].face});
  ASSERT_FALSE(lost.empty());
  Repairer damaged(sc, gait, 1, false);
  for (const RollKey& k : lost) damaged.loseRoll(k);
  const Repair r = damaged.mission(start, 0.0);
  ASSERT_TRUE(r.ok) << r.change;
  for (const Segment& g : r.segments) {
    if (g.mode() != Mode::kRoll) continue;
    const auto& st = g.roll().steps;
    for (std::size_t k = 1; k < st.size(); ++k) {
      const RollKey roll{sortedFace(st[k - 1].face), sortedFace(st[k].face)};
      for (const RollKey& l : lost)
        EXPECT_FALSE(roll == RollKey(sortedFace(l.first), sortedFace(l.second)))
            << faceText(roll.first) << "->" << faceText(roll.second) << " was lost";
    }
  }
}

// A leg on the ground from `from` on face (0, 4, 10) to `goal` within 0.3 m.
LegRequest legTo(const Tensegrity& body, const Vec2& from, double yaw, const Vec2& goal) {
  LegRequest q;
  q.start = body.restingPose(kGround, 0.0, {0, 4, 10}, from, yaw);
  q.goal = goal;
  q.tolerance = 0.3;
  return q;
}

TEST(Repairer, ALocalRepairRejoinsTheOldPlanAFewRollsAheadWithRealRolls) {
  const Scenario sc = openFloor();
  const Tensegrity body(sc.robot.tensegrity);
  Repairer repair(sc, everyRoll(body), 1, false);
  LegRequest q = legTo(body, Vec2(1, 1), 0.3, Vec2(6, 5));
  const Repair plan = repair.leg(q, 0.0);  // nothing ahead: the whole leg
  ASSERT_TRUE(plan.ok) << plan.change;
  ASSERT_GE(plan.steps.size(), 10u);
  EXPECT_EQ(plan.change.find("rejoining"), std::string::npos) << plan.change;
  // "Measured" at planned step 3: 5 cm and 4 cm off, 3 degrees turned.
  const RollStep& at = plan.steps[3];
  const Pose planned = poseOf(at, kGround);
  q.start = body.restingPose(kGround, 0.0, at.face, at.center.head<2>() + Vec2(0.05, -0.04),
                             body.yawOf(planned) + 3.0 * M_PI / 180.0);
  q.ahead.assign(plan.steps.begin() + 4, plan.steps.end());
  const Repair r = repair.leg(q, 0.0);
  ASSERT_TRUE(r.ok) << r.change;
  EXPECT_NE(r.change.find("rejoining"), std::string::npos) << r.change;
  // The tail is the old plan's, unchanged, from at most 7 rolls ahead on; the part before it
  // starts at the measured pose, is made of the body's exact rolls and ends near the planned step
  // just before the tail, on its face.
  std::size_t tail = 0;
  while (tail < r.steps.size() && tail < plan.steps.size() &&
         r.steps[r.steps.size() - 1 - tail].center ==
             plan.steps[plan.steps.size() - 1 - tail].center)
    ++tail;
  ASSERT_GE(tail + 4 + 7, plan.steps.size());
  ASSERT_LT(tail, r.steps.size());
  const std::size_t join = r.steps.size() - tail;  // the tail's first step in r
  const RollStep& rejoined = plan.steps[plan.steps.size() - tail - 1];
  EXPECT_EQ(sortedFace(r.steps[join - 1].face), sortedFace(rejoined.face));
  EXPECT_LE((r.steps[join - 1].center - rejoined.center).head<2>().norm(), q.rejoin_m + 1e-9);
  EXPECT_LT((r.steps[0].center - q.start.center).norm(), 1e-9);
  ASSERT_GE(join, 2u);
  for (std::size_t k = 1; k < join; ++k) {
    const Pose p = body.roll(poseOf(r.steps[k - 1], kGround), body.faceIndex(r.steps[k].face));
    EXPECT_LT((p.center - r.steps[k].center).norm(), 1e-6) << k;
  }
}

TEST(Repairer, RepairsKeepTheExecutionMarginAndTheRollCheckSeesTheMeasuredPose) {
  Scenario sc = openFloor();
  Obstacle wall;  // a wall the straight path from (1, 1) to (7, 1) passes beside
  wall.type = ShapeType::kBox;
  wall.center = Vec3(4.0, 1.9, 0.5);
  wall.size = Vec3(2.0, 0.6, 1.0);
  sc.world.obstacles = {wall};
  const Tensegrity body(sc.robot.tensegrity);
  Repairer repair(sc, everyRoll(body), 2, false);
  LegRequest q = legTo(body, Vec2(1, 1.1), 0.0, Vec2(7, 1));
  q.margin = 0.12;
  const Repair r = repair.leg(q, 0.0);
  ASSERT_TRUE(r.ok) << r.change;
  const world::World w(sc.world);
  const rolling::RollingCollision wide(w, body, kGround, sc.robot.tensegrity.clearance + q.margin);
  for (std::size_t k = 1; k < r.steps.size(); ++k)
    EXPECT_TRUE(wide.rollValid(poseOf(r.steps[k - 1], kGround), body.faceIndex(r.steps[k].face)))
        << "roll " << k << " is closer than clearance + margin";
  // The roll check: a roll that ends inside a small sphere is not clear; the same roll (same face,
  // same heading) 3 m away is.
  Scenario open = openFloor();
  const Pose from = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(2, 2), 0.3);
  const int to = body.faceIndex({0, 4, 8});
  Obstacle ball;
  ball.type = ShapeType::kSphere;
  ball.center = body.roll(from, to).center;
  ball.radius = 0.05;
  open.world.obstacles = {ball};
  Repairer check(open, everyRoll(body), 1, false);
  EXPECT_FALSE(check.rollClear(from, {0, 4, 8}, 0.0));
  const Pose away = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(5, 5), 0.3);
  EXPECT_TRUE(check.rollClear(away, {0, 4, 8}, 0.0));
}

// The identification rule (docs/execute.md, Faults), scores worked by hand: +1 for a roll a
// library lists as lost that missed, -1 for a roll it keeps that missed (a roll's misses count
// once), -1 for a landing of a roll it lists as lost, over the rolls since the miss that gives the
// best score.
TEST(SuspectFaults, TheLibrariesThatExplainTheMissesBestAreTheSuspects) {
  const RollKey r0{{0, 4, 10}, {0, 4, 8}}, r1{{0, 4, 8}, {0, 4, 10}}, r2{{0, 4, 8}, {2, 4, 8}},
      r3{{2, 4, 8}, {0, 4, 8}};
  const std::vector<std::set<RollKey>> lost{{r1, r2}, {r1, r3}, {r3}, {r1, r2, r3}};
  using O = std::vector<std::pair<RollKey, bool>>;
  // One miss is not evidence enough (A, B and D score 1).
  EXPECT_TRUE(suspectFaults(lost, O{{r0, false}, {r1, true}}, 2).empty());
  // Nor is one roll that misses twice: an intact body that cannot make it there.
  EXPECT_TRUE(suspectFaults(lost, O{{r1, true}, {r1, true}}, 2).empty());
  // r1 and r2 missed: A and D score 2, B 0 (its kept r2 missed), C -2.
  EXPECT_EQ(suspectFaults(lost, O{{r0, false}, {r1, true}, {r2, true}}, 2),
            (std::vector<std::size_t>{0, 3}));
  // Then r3 landed: D, which lists it as lost, falls to 1; A alone is the suspect.
  EXPECT_EQ(suspectFaults(lost, O{{r1, true}, {r2, true}, {r3, false}}, 2),
            (std::vector<std::size_t>{0}));
  // A fault that comes late: r1 landed three times, then r1 and r2 missed. From the first miss on
  // A and D score 2 (the landings before it do not count).
  EXPECT_EQ(
      suspectFaults(lost, O{{r1, false}, {r1, false}, {r1, false}, {r1, true}, {r2, true}}, 2),
      (std::vector<std::size_t>{0, 3}));
  // A tie is broken by the landings before the window: r3 landed, then r1 and r2 missed. A and D
  // score 2 from the first miss; D lists r3, which landed: A alone.
  EXPECT_EQ(suspectFaults(lost, O{{r3, false}, {r1, true}, {r2, true}}, 2),
            (std::vector<std::size_t>{0}));
  // An intact body's scatter: a miss of r1, r1 and r0 landing, a miss of r2. A scores
  // 1 - 1 + 0 + 1 = 1 from the first miss, 1 from the last: below the evidence needed.
  EXPECT_TRUE(suspectFaults(lost, O{{r1, true}, {r1, false}, {r0, false}, {r2, true}}, 2).empty());
}

// A damaged body's library (docs/execute.md, A damaged body's library): after useLibrary every
// repair plans around its lost rolls, and revertLibrary gives back the intact body's plans.
TEST(Repairer, ADamagedBodysLibraryIsPlannedAroundAndCanBeGivenBack) {
  const RollingMission mission = rollingMission();
  const Scenario& sc = mission.sc;
  const Tensegrity body(sc.robot.tensegrity);
  const Pose& start = mission.start;
  const Repair& first = mission.first;
  ASSERT_TRUE(first.ok) << first.change;
  // The damaged library: the geometric outcomes, with every roll out of the intact plan's first
  // three faces lost.
  PrimitiveData d =
      io::parsePrimitives(PrimitiveLibrary::geometric(body).toJson(), "cable_break-7.json");
  d.version = 2;
  std::set<RollKey> lost;
  const auto& steps = first.segments.front().roll().steps;
  for (std::size_t k = 0; k < 3 && k < steps.size(); ++k) {
    const int f = body.faceIndex(steps[k].face);
    for (const Neighbour& nb : body.neighbours(f)) {
      PrimitiveLostRoll l;
      l.from = sortedFace(body.faces()[f]);
      l.to = sortedFace(body.faces()[nb.face]);
      d.lost.push_back(l);
      lost.insert({l.from, l.to});
    }
  }
  Repairer repair(sc, mission.gait, 1, false);
  repair.useLibrary(d, lost);
  EXPECT_TRUE(repair.damaged());
  const Repair r = repair.mission(start, 0.0);
  // The start's every roll is lost: no rolling plan leaves it.
  EXPECT_FALSE(r.ok) << r.change;
  // A leg from a face whose rolls are kept is found, and never rolls a lost one.
  FaceNodes other = body.faces()[0];
  for (const FaceNodes& f : body.faces()) {
    bool listed = false;
    for (const RollKey& l : lost) listed = listed || l.first == sortedFace(f);
    if (!listed) {
      other = f;
      break;
    }
  }
  LegRequest q = legTo(body, Vec2(1, 1), 0.3, Vec2(6, 5));
  q.start = body.restingPose(kGround, 0.0, other, Vec2(1, 1), 0.3);
  const Repair leg = repair.leg(q, 0.0);
  ASSERT_TRUE(leg.ok) << leg.change;
  for (std::size_t k = 1; k < leg.steps.size(); ++k)
    EXPECT_EQ(lost.count({sortedFace(leg.steps[k - 1].face), sortedFace(leg.steps[k].face)}), 0u)
        << "roll " << k << " is lost in the damaged library";
  repair.revertLibrary();
  EXPECT_FALSE(repair.damaged());
  const Repair back = repair.mission(start, 0.0);
  ASSERT_TRUE(back.ok) << back.change;
  const auto& again = back.segments.front().roll().steps;
  ASSERT_EQ(again.size(), steps.size());
  EXPECT_LT((again.back().center - steps.back().center).norm(), 1e-9);
}

}  // namespace
}  // namespace tensegrone::execute::detail
