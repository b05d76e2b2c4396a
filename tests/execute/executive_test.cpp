// The closed-loop executive on one-roll plans: a roll that does not happen is noticed from the
// measured face and repaired; a broken cable that makes the only roll impossible ends the run at
// rest with the reason; the fault syntax.
#include <gtest/gtest.h>

#include "tensegrone/core/error.hpp"
#include "tensegrone/execute/detail/repair.hpp"
#include "tensegrone/execute/executive.hpp"
#include "tensegrone/io/primitives_json.hpp"
#include "tensegrone/sim/bspline.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"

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
  // The robot waited a fixed slot for the planner (deterministic), which is in the mission's time;
  // the measured CPU time is kept apart.
  EXPECT_DOUBLE_EQ(r.trace.replans[0].wait_s, es.leg_wait_s);
  EXPECT_DOUBLE_EQ(r.planning_s, es.leg_wait_s);
  EXPECT_GT(r.trace.replans[0].planning_ms, 0.0);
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
  // A broken cable tips the body elsewhere, onto (0, 9, 10), whose centre is within the goal's
  // tolerance (the goal asks for no face): with the rolls it has no command for planned around,
  // nothing more is needed, and the run ends there at rest.
  es.faults = parseFaults("cable_break:0@roll:1");
  const ClosedLoopRun b = runClosedLoop(sc, plan, gait, nominal(), es);
  ASSERT_EQ(b.trace.rolls.size(), 1u);
  EXPECT_NE(b.trace.rolls[0].measured.face, (FaceNodes{0, 4, 8}));
  EXPECT_LT(b.trace.end_error_m, sc.goal.tolerance);
  EXPECT_EQ(b.trace.verdict, Verdict::kReached) << b.trace.reason;
}

// A damaged body's library with the geometric outcomes and `lost` lost (docs/execute.md).
FaultLibrary faultLibrary(const Tensegrity& body, const std::string& fault,
                          const std::vector<std::pair<FaceNodes, FaceNodes>>& lost) {
  FaultLibrary f;
  f.fault = fault;
  f.data = io::parsePrimitives(PrimitiveLibrary::geometric(body).toJson(), fault + ".json");
  f.data.version = 2;
  for (const auto& [from, to] : lost) {
    PrimitiveLostRoll l;
    l.from = from;
    l.to = to;
    f.data.lost.push_back(l);
  }
  return f;
}

TEST_F(OneRoll, TheFaultWhoseLibraryExplainsTheMissesIsNamedAndPlannedWith) {
  // The roll's own cable jams: its command misses. The library of cable_stuck:0 lists that roll
  // as lost (it explains the miss), that of cable_stuck:5 keeps it: the executive names the
  // first, replans the mission with its library, finds nothing (the only roll is lost), goes back
  // to the intact body's library and stops at rest naming the suspect. (One roll has no second
  // roll to miss: the evidence asked for is one miss; the rule's scores: SuspectFaults.)
  ExecuteSettings es;
  es.faults = parseFaults("cable_stuck:0@roll:1");
  es.min_fault_evidence = 1;
  es.fault_libraries = {faultLibrary(body, "cable_stuck:0", {{{0, 4, 10}, {0, 4, 8}}}),
                        faultLibrary(body, "cable_stuck:5", {{{0, 4, 8}, {0, 4, 10}}})};
  const ClosedLoopRun r = runClosedLoop(sc, plan, gait, nominal(), es);
  EXPECT_EQ(r.trace.rolls.size(), 2u);
  int switches = 0;
  for (const ReplanRecord& p : r.trace.replans) {
    if (p.why.find("single out") == std::string::npos) continue;
    ++switches;
    EXPECT_EQ(p.scope, "mission");
    EXPECT_NE(p.why.find("after roll 1: the rolls' outcomes single out cable_stuck:0"),
              std::string::npos)
        << p.why;
    EXPECT_EQ(p.why.find("cable_stuck:5"), std::string::npos) << p.why;
    EXPECT_FALSE(p.ok);
    EXPECT_NE(p.change.find("back to the intact body's library"), std::string::npos) << p.change;
  }
  EXPECT_EQ(switches, 1);
  EXPECT_NE(r.trace.verdict, Verdict::kReached);
  EXPECT_NE(r.trace.reason.find("suspects: cable_stuck:0"), std::string::npos) << r.trace.reason;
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

TEST_F(OneRoll, AContactWithAnObstacleItDidNotKnowIsLearntRepairedAndJudged) {
  // A low slab under the node that comes down (node 8): the body lands on it, on its face. The
  // sensing range is far below the rod's radius, so the robot learns of it by touch only.
  const Pose p1 = body.roll(body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(0.5, 0.5), 0.3),
                            body.faceIndex({0, 4, 8}));
  const Vec3 n8 = body.worldNodes(p1)[8];
  Obstacle slab;
  slab.type = ShapeType::kBox;
  slab.center = Vec3(n8.x(), n8.y(), 0.004);  // 8 mm: the face still counts as down
  slab.size = Vec3(0.2, 0.2, 0.008);
  ExecuteSettings es;
  es.unknown_obstacles = {slab};
  es.sensing_range_m = 1e-4;
  const ClosedLoopRun r = runClosedLoop(sc, plan, gait, nominal(), es);
  ASSERT_FALSE(r.trace.unexpected_contacts.empty());
  EXPECT_EQ(r.trace.unexpected_contacts[0].obstacle, 0);  // the simulated world's first obstacle
  ASSERT_FALSE(r.trace.replans.empty());
  EXPECT_NE(r.trace.replans[0].why.find("touched obstacle 0"), std::string::npos)
      << r.trace.replans[0].why;
  EXPECT_EQ(r.trace.verdict, Verdict::kUnexpectedContact) << r.trace.reason;
  EXPECT_EQ(r.trace.reason.rfind("touched obstacle 0", 0), 0u) << r.trace.reason;
  // Learnt: the repair plans in a world with the slab, where the body resting on it has no valid
  // start, so nothing reaches the goal and it stops at rest.
  EXPECT_NE(r.trace.reason.find("then stopped at rest"), std::string::npos) << r.trace.reason;
  // Without the slab: no contact, no replan, reached.
  es.unknown_obstacles.clear();
  const ClosedLoopRun clear = runClosedLoop(sc, plan, gait, nominal(), es);
  EXPECT_TRUE(clear.trace.unexpected_contacts.empty());
  EXPECT_TRUE(clear.trace.replans.empty());
  EXPECT_EQ(clear.trace.verdict, Verdict::kReached) << clear.trace.reason;
}

TEST_F(OneRoll, AnEndOutsideTheGoalIsApproachedAgainABoundedNumberOfTimes) {
  // The plan's roll ends 0.3 m short of the goal (tolerance 0.15): every roll passes its check,
  // but the body is not at the goal after the last one.
  const Vec2 beyond =
      end + 0.3 * (end - plan.segments[0].roll().steps[0].center.head<2>()).normalized();
  sc.goal.position = Vec3(beyond.x(), beyond.y(), 0.0);
  ExecuteSettings es;
  es.max_final_approaches = 0;
  const ClosedLoopRun none = runClosedLoop(sc, plan, gait, nominal(), es);
  EXPECT_TRUE(none.trace.replans.empty());
  EXPECT_EQ(none.trace.verdict, Verdict::kOffTolerance) << none.trace.reason;
  es.max_final_approaches = 2;
  const ClosedLoopRun again = runClosedLoop(sc, plan, gait, nominal(), es);
  ASSERT_FALSE(again.trace.replans.empty());
  EXPECT_EQ(again.trace.replans[0].why.rfind("final approach: ended ", 0), 0u)
      << again.trace.replans[0].why;
  int approaches = 0;
  for (const ReplanRecord& p : again.trace.replans)
    approaches += p.why.rfind("final approach", 0) == 0 && p.scope == "leg" ? 1 : 0;
  EXPECT_GE(approaches, 1);
  EXPECT_LE(approaches, es.max_final_approaches);
  EXPECT_NE(again.trace.verdict, Verdict::kReached);  // one command only: no roll gets there
  EXPECT_FALSE(again.trace.reason.empty());
}

TEST_F(OneRoll, ARollThatWouldPassCloserThanTheMarginIsRepairedFirst) {
  // A known ball 0.12 m beyond the node the roll swings farthest: clear at the rolling clearance
  // (0.05 m), not at the clearance plus the default execution margin (0.15 m).
  const Pose p0 = detail::poseOf(plan.segments[0].roll().steps[0], kGround);
  const Pose p1 = detail::poseOf(plan.segments[0].roll().steps[1], kGround);
  const Vec3 dir =
      Vec3(p1.center.x() - p0.center.x(), p1.center.y() - p0.center.y(), 0).normalized();
  Vec3 far = body.worldNodes(p1)[0];
  for (const Vec3& n : body.worldNodes(p1))
    if (n.dot(dir) > far.dot(dir)) far = n;
  Obstacle ball;
  ball.type = ShapeType::kSphere;
  ball.radius = 0.05;
  ball.center = far + (0.12 + ball.radius) * dir;
  sc.world.obstacles = {ball};
  ExecuteSettings es;
  es.execution_margin = 0.0;
  const ClosedLoopRun plain = runClosedLoop(sc, plan, gait, nominal(), es);
  EXPECT_TRUE(plain.trace.replans.empty());
  EXPECT_EQ(plain.trace.verdict, Verdict::kReached) << plain.trace.reason;
  es.execution_margin = ExecuteSettings{}.execution_margin;
  const ClosedLoopRun wide = runClosedLoop(sc, plan, gait, nominal(), es);
  ASSERT_FALSE(wide.trace.replans.empty());
  EXPECT_NE(wide.trace.replans[0].why.find("from the measured pose is not clear"),
            std::string::npos)
      << wide.trace.replans[0].why;
  // The one roll with a command is the only way: the repair falls back to the clearance alone
  // (the margin is kept where a path keeps it), and the check then lets that roll go.
  EXPECT_NE(wide.trace.replans[0].change.find("(no margin)"), std::string::npos)
      << wide.trace.replans[0].change;
  ASSERT_EQ(wide.trace.rolls.size(), 1u);
  EXPECT_EQ(wide.trace.verdict, Verdict::kReached) << wide.trace.reason;
}

TEST_F(OneRoll, AGustThatPushesTheBodyOffIsNoticedFromTheMeasuredPose) {
  ExecuteSettings es;
  es.faults = parseFaults("gust:40:0:0@t:0.1:0.5");  // while the body settles before the roll
  const ClosedLoopRun r = runClosedLoop(sc, plan, gait, nominal(), es);
  ASSERT_FALSE(r.trace.replans.empty());
  EXPECT_EQ(r.trace.replans[0].why.rfind("leg start: ", 0), 0u) << r.trace.replans[0].why;
  // The measured start is far from the planned one: the gust moved the body.
  ASSERT_FALSE(r.executed.segments.empty());
  const Vec3 planned = plan.segments[0].roll().steps[0].center;
  EXPECT_GT((r.executed.segments[0].roll().steps[0].center - planned).head<2>().norm(),
            es.tolerance.center_m);
  // It reaches the goal, or it stops at rest with the reason.
  if (r.trace.verdict != Verdict::kReached) {
    EXPECT_FALSE(r.trace.reason.empty());
  }
}

// A plan that takes off at once (a damaged body's oracle plan can: docs/execute.md) and hops onto a
// box's rollable top: the body starts at the scenario's start, and touching down on the top the
// next leg rolls on is the landing the plan asks for, no unexpected contact (docs/execute.md,
// Unexpected contacts). The body ends resting on the top: it did touch the box.
TEST(Touchdown, AFlightsLandingOnItsTopIsNoContact) {
  const Tensegrity body(kL, 45.0);
  Scenario sc = flatScenario(Vec2(1.2, 0.0));
  Obstacle box;
  box.type = ShapeType::kBox;
  box.center = Vec3(1.2, 0.0, 0.15);
  box.size = Vec3(1.2, 1.2, 0.3);
  box.top_rollable = true;
  sc.world.obstacles = {box};
  sc.start.position = Vec2(-0.8, 0.0);
  sc.start.face = {0, 9, 10};
  sc.goal.on = 0;
  const Pose p0 = body.restingPose(kGround, 0.0, {0, 9, 10}, sc.start.position, 0.0);
  const Pose p1 = body.restingPose(0, 0.3, {0, 9, 10}, Vec2(1.2, 0.0), 0.0);
  FlySegment fly;
  fly.knot_interval_s = 0.5;
  const Vec3 a = p0.center, b = p1.center, up(0, 0, 0.8);
  fly.control_points = {a, a, a, a + up, 0.5 * (a + b) + up, b + up, b, b, b};
  RollSegment land;
  land.on = 0;
  land.steps = {stepOf(p1, "landing")};
  land.steps[0].t = sim::flightDuration(fly);
  Plan plan;
  plan.segments = {fly, land};
  const ClosedLoopRun r = runClosedLoop(sc, plan, GaitTable{}, nominal(), ExecuteSettings{});
  ASSERT_EQ(r.trace.flights.size(), 1u);
  EXPECT_GT(r.trace.flights[0].landed.center.z(), 0.3 + 0.05);  // resting on the box's top
  EXPECT_LT((r.trace.flights[0].landed.center - b).head<2>().norm(), 0.1);
  EXPECT_TRUE(r.trace.unexpected_contacts.empty());
  EXPECT_EQ(r.trace.verdict, Verdict::kReached) << r.trace.reason;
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

// calibrate --faults: a body's faults hold from the start, so a time is refused, saying why.
TEST(Faults, ABodysFaultsHaveNoTime) {
  const auto f = parseBodyFaults("cable_break:3,cable_stuck:23");
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].kind, FaultKind::kCableBreak);
  EXPECT_EQ(f[0].cable, 3);
  EXPECT_EQ(f[1].kind, FaultKind::kCableStuck);
  EXPECT_EQ(f[1].cable, 23);
  EXPECT_EQ(toString(f[0]), "cable_break:3");
  const std::pair<const char*, const char*> bad[] = {
      {"cable_break:3@roll:2", "from the start: drop '@roll:2'"},
      {"cable_stuck:1@t:0", "drop '@t:0'"},
      {"gust:1:2:3", "cable_break:C or cable_stuck:C"},
      {"roll_fail", "cable_break:C or cable_stuck:C"},
      {"cable_break:24", "0..23"}};
  for (const auto& [spec, why] : bad) {
    try {
      parseBodyFaults(spec);
      ADD_FAILURE() << spec << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tensegrone::execute
