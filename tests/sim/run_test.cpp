// runPlan on small hand-made plans: a roll lands where the rigid model says, a roll from a face
// that is not down ends the run wrong_face, a flight tracks its curve and lands on its takeoff
// face, the same seed gives the same numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tensegrone/sim/bspline.hpp"
#include "tensegrone/sim/flight.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {
namespace {

constexpr double kL = 0.8;

Scenario flatScenario() {
  Scenario s;
  s.world.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
  s.robot.tensegrity.rod_length = kL;
  s.robot.tensegrity.open_face_apex_deg = 45.0;
  s.goal.tolerance = 0.1;
  return s;
}

RollStep stepOf(const Pose& p, double t, const char* primitive) {
  RollStep s;
  s.t = t;
  s.primitive = primitive;
  s.face = p.face;
  s.center = p.center;
  s.rotation = p.rotation;
  return s;
}

// A one-roll plan from (0, 4, 10) onto (0, 4, 8), the exact roll as its step 1.
Plan oneRoll(const Tensegrity& body, FaceNodes start) {
  const Pose p0 = body.restingPose(kGround, 0.0, start, Vec2(0.5, 0.5), 0.3);
  const Pose p1 = body.roll(p0, body.faceIndex({0, 4, 8}));
  Plan plan;
  RollSegment seg;
  seg.steps = {stepOf(p0, 0.0, "start"), stepOf(p1, 0.0, "LD")};
  plan.segments.push_back(seg);
  return plan;
}

// The command the search finds for this roll (tests/sim/gait_test.cpp runs it alone).
const GaitTable& oneRollGait() {
  static const GaitTable table = [] {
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
  }();
  return table;
}

RunSettings nominal() {
  RunSettings r;
  r.physics = physicsDefaults(kL);
  return r;
}

TEST(RunPlan, ARollLandsWhereTheRigidModelSays) {
  const Scenario sc = flatScenario();
  const Tensegrity body(sc.robot.tensegrity);
  const Plan plan = oneRoll(body, {0, 4, 10});
  ASSERT_EQ(oneRollGait().rolls.size(), 1u);
  ASSERT_TRUE(oneRollGait().rolls[0].verified);
  const RunTrace t = runPlan(sc, plan, oneRollGait(), nominal());
  ASSERT_EQ(t.rolls.size(), 1u);
  EXPECT_EQ(t.rolls[0].measured.face, (FaceNodes{0, 4, 8}));
  EXPECT_EQ(t.rolls[0].planned_face, (FaceNodes{0, 4, 8}));
  // Open loop from a sagging start: within 5 % of L of the rigid roll's centre.
  const double err = (t.rolls[0].measured.center - t.rolls[0].planned_center).head<2>().norm();
  EXPECT_LT(err, 0.05 * kL);
  ASSERT_EQ(t.legs.size(), 1u);
  EXPECT_EQ(t.legs[0].verdict, Verdict::kReached) << t.legs[0].reason;
  EXPECT_NEAR(t.rolled_m,
              body.rolls()[0].travel > 0 ? (plan.segments[0].roll().steps[1].center -
                                            plan.segments[0].roll().steps[0].center)
                                               .head<2>()
                                               .norm()
                                         : 0.0,
              1e-12);
  EXPECT_GT(t.steps, 0);
  EXPECT_TRUE(t.unexpected_contacts.empty());

  const RunTrace again = runPlan(sc, plan, oneRollGait(), nominal());
  EXPECT_EQ(again.steps, t.steps);
  EXPECT_EQ(again.rolls[0].measured.center, t.rolls[0].measured.center);  // bit for bit
}

TEST(RunPlan, ARollFromAFaceThatIsNotDownEndsWrongFace) {
  const Scenario sc = flatScenario();
  const Tensegrity body(sc.robot.tensegrity);
  Plan plan = oneRoll(body, {0, 4, 10});
  // Start the body on (0, 4, 8) but command the roll from (0, 4, 10).
  const Pose other = body.restingPose(kGround, 0.0, {0, 4, 8}, Vec2(0.5, 0.5), 0.3);
  plan.segments[0].roll().steps[0].face = other.face;
  plan.segments[0].roll().steps[0].center = other.center;
  plan.segments[0].roll().steps[0].rotation = other.rotation;
  Segment next = plan.segments[0];
  next.roll().steps[0] = oneRoll(body, {0, 4, 10}).segments[0].roll().steps[0];
  plan.segments[0].roll().steps.resize(1);
  plan.segments.push_back(next);
  const RunTrace t = runPlan(sc, plan, oneRollGait(), nominal());
  EXPECT_EQ(t.verdict, Verdict::kWrongFace);
  EXPECT_TRUE(t.rolls.empty());
}

// A hop: up 0.6 m and 0.8 m along x, landing; the ends of the curve rest (docs/plan.md).
TEST(RunPlan, AFlightTracksItsCurveAndLandsOnItsTakeoffFace) {
  const Scenario sc = flatScenario();
  const Tensegrity body(sc.robot.tensegrity);
  const Pose p0 = body.restingPose(kGround, 0.0, {0, 9, 10}, Vec2(0.0, 0.0), 0.0);
  Plan plan;
  RollSegment start;
  start.steps = {stepOf(p0, 0.0, "start")};
  FlySegment fly;
  fly.knot_interval_s = 0.5;
  const Vec3 a = p0.center, up(0, 0, 0.6), dx(0.8, 0, 0);
  fly.control_points = {a, a, a, a + up, a + up + 0.5 * dx, a + up + dx, a + dx, a + dx, a + dx};
  Pose p1 = p0;
  p1.center = a + dx;
  RollSegment land;
  land.steps = {stepOf(p1, 3.0, "landing")};
  plan.segments = {start, fly, land};
  Scenario goal = sc;
  goal.goal.position = p1.center;
  EXPECT_NEAR(flightDuration(fly), 3.0, 1e-12);
  const RunTrace t = runPlan(goal, plan, GaitTable{}, nominal());
  ASSERT_EQ(t.flights.size(), 1u);
  EXPECT_LT(t.flights[0].max_tracking_error_m, 0.05 * kL);
  EXPECT_LT(t.flights[0].rms_tracking_error_m, 0.025 * kL);
  EXPECT_EQ(t.flights[0].landing_face, (FaceNodes{0, 9, 10}));
  EXPECT_LT((t.flights[0].landed.center - p1.center).head<2>().norm(), 0.04 * kL);
  EXPECT_EQ(t.verdict, Verdict::kReached) << t.reason;
  std::printf("flight: max %.4f rms %.4f landed %.4f %.4f\n", t.flights[0].max_tracking_error_m,
              t.flights[0].rms_tracking_error_m, t.flights[0].landed.center.x(),
              t.flights[0].landed.center.y());
}

// A flight that turns the body: the landing pose is the take-off's turned by 10° about the
// vertical, 1.6 m away. The octocopter turns its held attitude by the planned change and against
// the turn and shift a landing on that face gives by itself (landingDrift, measured by a vertical
// hop), so the body lands at the planned yaw and centre.
TEST(RunPlan, AFlightLandsAtThePlannedYawAndCentre) {
  const Scenario sc = flatScenario();
  const Tensegrity body(sc.robot.tensegrity);
  const FaceNodes face{0, 9, 10};
  const Pose p0 = body.restingPose(kGround, 0.0, face, Vec2(-0.8, -0.2), -107.0 * M_PI / 180.0);
  const Pose p1 = body.restingPose(kGround, 0.0, face, Vec2(0.7, 0.3), -97.0 * M_PI / 180.0);
  Plan plan;
  RollSegment start;
  start.steps = {stepOf(p0, 0.0, "start")};
  FlySegment fly;
  fly.knot_interval_s = 0.5;
  const Vec3 a = p0.center, b = p1.center, up(0, 0, 1.0);
  fly.control_points = {a, a, a, a + up, 0.5 * (a + b) + up, b + up, b, b, b};
  RollSegment land;
  land.steps = {stepOf(p1, 3.0, "landing")};
  plan.segments = {start, fly, land};
  Scenario goal = sc;
  goal.goal.position = p1.center;
  // Without the compensation a landing on this face turns the body by itself (about -0.75°).
  const LandingDrift drift = landingDrift(body, physicsDefaults(kL), face);
  EXPECT_GT(std::abs(drift.turn_deg), 0.3);
  const RunTrace t = runPlan(goal, plan, GaitTable{}, nominal());
  ASSERT_EQ(t.flights.size(), 1u);
  ASSERT_EQ(t.flights[0].landing_face, face);
  EXPECT_LT(angleDiffDeg(t.flights[0].landed.yaw_deg, body.yawOf(p1) * 180.0 / M_PI), 0.1);
  EXPECT_LT((t.flights[0].landed.center - p1.center).head<2>().norm(), 0.0125 * kL);
  EXPECT_EQ(t.verdict, Verdict::kReached) << t.reason;
  std::printf("landed yaw %.4f planned %.4f centre off %.4f (drift %.3f deg, %.4f %.4f m)\n",
              t.flights[0].landed.yaw_deg, body.yawOf(p1) * 180.0 / M_PI,
              (t.flights[0].landed.center - p1.center).head<2>().norm(), drift.turn_deg,
              drift.shift_m.x(), drift.shift_m.y());
}

}  // namespace
}  // namespace tensegrone::sim
