// The closed-loop executive on one-roll plans: a roll that does not happen is noticed from the
// measured face and repaired; a broken cable that makes the only roll impossible ends the run at
// rest with the reason; the fault syntax.
#include <gtest/gtest.h>

#include "tensegrone/core/error.hpp"
#include "tensegrone/execute/executive.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::execute {
namespace {

constexpr double kL = 0.8;

Scenario flatScenario(const Vec2& goal) {
  Scenario s;
  s.world.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
  s.robot.tensegrity.rod_length = kL;
  s.robot.tensegrity.open_face_apex_deg = 45.0;
  s.goal.position = Vec3(goal.x(), goal.y(), 0.0);
  s.goal.tolerance = 0.15;
  return s;
}

RollStep stepOf(const Pose& p, const char* primitive) {
  RollStep s;
  s.primitive = primitive;
  s.face = p.face;
  s.center = p.center;
  s.rotation = p.rotation;
  return s;
}

// One roll from (0, 4, 10) onto (0, 4, 8), the exact roll as step 1 (tests/sim/run_test.cpp).
Plan oneRoll(const Tensegrity& body) {
  const Pose p0 = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(0.5, 0.5), 0.3);
  const Pose p1 = body.roll(p0, body.faceIndex({0, 4, 8}));
  Plan plan;
  RollSegment seg;
  seg.steps = {stepOf(p0, "start"), stepOf(p1, "LD")};
  plan.segments.push_back(seg);
  return plan;
}

// The command the gait search finds for that roll (cable 0 contracted by 45 %).
GaitTable oneRollGait() {
  const Tensegrity body(kL, 45.0);
  GaitRoll g;
  g.from = {0, 4, 10};
  g.to = {0, 4, 8};
  g.cables = {0};
  g.rest_change_m = {-0.45 * body.cableLength()};
  g.timeout_s = 6.0;
  g.verified = true;
  GaitTable t;
  t.rolls.push_back(g);
  return t;
}

sim::RunSettings nominal() {
  sim::RunSettings r;
  r.physics = physicsDefaults(kL);
  return r;
}

struct OneRoll : ::testing::Test {
  Tensegrity body{kL, 45.0};
  Plan plan = oneRoll(body);
  Vec2 end = plan.segments[0].roll().steps[1].center.head<2>();
  Scenario sc = flatScenario(end);
  GaitTable gait = oneRollGait();
};

TEST_F(OneRoll, ALostRollCommandIsNoticedAndRepaired) {
  ExecuteSettings es;
  es.faults = parseFaults("roll_fail@roll:1");
  const ClosedLoopRun r = runClosedLoop(sc, plan, gait, nominal(), es);
  ASSERT_EQ(r.trace.rolls.size(), 2u);
  EXPECT_EQ(r.trace.rolls[0].measured.face, (FaceNodes{0, 4, 10}));  // the lost command
  EXPECT_EQ(r.trace.rolls[1].measured.face, (FaceNodes{0, 4, 8}));
  ASSERT_EQ(r.trace.replans.size(), 1u);
  EXPECT_EQ(r.trace.replans[0].scope, "leg");
  EXPECT_TRUE(r.trace.replans[0].ok);
  EXPECT_NE(r.trace.replans[0].why.find("face (0, 4, 10) down"), std::string::npos)
      << r.trace.replans[0].why;
  EXPECT_EQ(r.trace.verdict, Verdict::kReached) << r.trace.reason;
  EXPECT_LT(r.trace.end_error_m, sc.goal.tolerance);
  // The robot waited for the planner: its time is in the mission's.
  EXPECT_GT(r.planning_s, 0.0);
  EXPECT_GE(r.trace.sim_s, r.trace.rolls.back().measured.t + r.planning_s - 1e-9);
  // The executed plan holds the one roll the body really made, from the measured start.
  ASSERT_EQ(r.executed.segments.size(), 1u);
  const auto& steps = r.executed.segments[0].roll().steps;
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[1].face, (FaceNodes{0, 4, 8}));
  EXPECT_LT((steps[1].center - r.trace.rolls[1].measured.center).head<2>().norm(), 0.05 * kL);
  EXPECT_TRUE(r.executed.executed);
  EXPECT_EQ(r.executed.cost.rolls, 1);
}

TEST_F(OneRoll, AStuckCableThatLosesTheOnlyRollStopsAtRestWithTheReason) {
  ExecuteSettings es;
  es.faults = parseFaults("cable_stuck:0@roll:1");  // the roll's own cable: it never contracts
  const ClosedLoopRun r = runClosedLoop(sc, plan, gait, nominal(), es);
  EXPECT_EQ(r.trace.rolls.size(), static_cast<std::size_t>(es.max_failures_per_roll));
  for (const RollRecord& rec : r.trace.rolls) EXPECT_EQ(rec.measured.face, (FaceNodes{0, 4, 10}));
  EXPECT_NE(r.trace.verdict, Verdict::kReached);
  EXPECT_NE(r.trace.reason.find("no plan reaches the goal"), std::string::npos) << r.trace.reason;
  EXPECT_NE(r.trace.reason.find("lost rolls: (0, 4, 10)->(0, 4, 8)"), std::string::npos)
      << r.trace.reason;
  ASSERT_FALSE(r.trace.replans.empty());
  EXPECT_EQ(r.trace.replans.back().scope, "none");
  // A broken cable tips the body elsewhere: no command from there, it stops at rest.
  es.faults = parseFaults("cable_break:0@roll:1");
  const ClosedLoopRun b = runClosedLoop(sc, plan, gait, nominal(), es);
  ASSERT_EQ(b.trace.rolls.size(), 1u);
  EXPECT_NE(b.trace.rolls[0].measured.face, (FaceNodes{0, 4, 8}));
  EXPECT_NE(b.trace.reason.find("no plan reaches the goal"), std::string::npos) << b.trace.reason;
}

TEST_F(OneRoll, AnObstacleSeenWithinTheSensingRangeIsAddedAndTheLegRepaired) {
  ExecuteSettings es;
  Obstacle o;
  o.type = ShapeType::kSphere;
  o.center = Vec3(3.0, 3.0, 0.3);
  o.radius = 0.3;
  es.unknown_obstacles = {o};
  es.sensing_range_m = 0.5;  // about 3 m away: not seen
  const ClosedLoopRun far = runClosedLoop(sc, plan, gait, nominal(), es);
  EXPECT_TRUE(far.trace.replans.empty());
  EXPECT_EQ(far.trace.verdict, Verdict::kReached) << far.trace.reason;
  es.sensing_range_m = 10.0;  // seen at the first measurement
  const ClosedLoopRun near = runClosedLoop(sc, plan, gait, nominal(), es);
  ASSERT_FALSE(near.trace.replans.empty());
  EXPECT_EQ(near.trace.replans[0].why, "leg start: saw an obstacle it did not know");
  EXPECT_TRUE(near.trace.replans[0].ok);
  EXPECT_EQ(near.trace.verdict, Verdict::kReached) << near.trace.reason;
}

TEST(Faults, ParsesEveryKindAndNamesAFaultyItem) {
  const auto f = parseFaults(
      "cable_break:3@roll:2,cable_stuck:23@t:1.5,gust:1:-2:0.5@t:4:0.5,"
      "roll_fail@roll:7");
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].kind, FaultKind::kCableBreak);
  EXPECT_EQ(f[0].cable, 3);
  EXPECT_EQ(f[0].at_roll, 2);
  EXPECT_EQ(f[1].kind, FaultKind::kCableStuck);
  EXPECT_DOUBLE_EQ(f[1].at_t, 1.5);
  EXPECT_EQ(f[2].kind, FaultKind::kGust);
  EXPECT_EQ(f[2].force, Vec3(1, -2, 0.5));
  EXPECT_DOUBLE_EQ(f[2].duration_s, 0.5);
  EXPECT_EQ(f[3].kind, FaultKind::kRollFail);
  EXPECT_EQ(f[3].at_roll, 7);
  EXPECT_TRUE(parseFaults("").empty());
  for (const char* bad :
       {"cable_break:24@roll:1", "cable_break:1", "gust:1:2@t:1:1", "gust:1:2:3@t:1",
        "roll_fail@t:2", "melt@roll:1", "cable_stuck:2@roll:0", "@roll:1"}) {
    try {
      parseFaults(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tensegrone::execute
