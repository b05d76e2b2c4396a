// verifyPlanInTruth (docs/verify.md, "Checking a map's plan against the truth"): a plan resting on
// a map top's label, on the map's estimate of its height, matched by position to the truth's top.
#include <gtest/gtest.h>

#include <algorithm>

#include "plan_fixtures.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

using testing::dump;
using testing::fillCosts;
using testing::hasRule;

struct Truth : ::testing::Test {
  Scenario sc = testing::smallScenario();  // box 0: a 2 x 2 m top at z = 2 around (10, 10)
  Tensegrity g{sc.robot.tensegrity};
  verify::VerifyOptions options;
  void SetUp() override {
    sc.start.on = 0;
    sc.start.position = Vec2(10, 10);
    sc.goal.on = 0;
    sc.goal.position = Vec3(10, 10, 2);
    options.support_tol_m = verify::truthSupportTolerance(0.1);
  }
  /// One roll on map top 0 (its label), its plane at `height`, from (x, y).
  Plan onMapTop(double height, const Vec2& xy) const {
    Plan p;
    p.robot = testing::robotOf(sc, g);
    p.scenario_sha256 = std::string(64, 'a');  // the map's scenario and file, not the truth's
    p.map_sha256 = std::string(64, 'b');
    const Pose a = g.restingPose(world::kMapSurfaceBase, height, sc.start.face, xy, 0.0);
    Segment s;
    s.roll() = testing::rollEast(g, a, 1, 0.0, sc.robot.tensegrity.roll_s);
    p.segments.push_back(s);
    const auto& st = s.roll().steps;
    p.cost.rolls = 1;
    p.cost.roll_length_m = (st[1].center - st[0].center).head<2>().norm();
    p.cost.energy = sc.robot.energy.roll_per_m * p.cost.roll_length_m;
    p.cost.duration_s = sc.robot.tensegrity.roll_s;
    return p;
  }
  std::vector<verify::Violation> inTruth(const Plan& p) const {
    return verify::verifyPlanInTruth(sc, world::World(sc.world), p, options);
  }
};

TEST_F(Truth, AMapTopsLabelIsTheTruthsTopUnderTheBody) {
  EXPECT_DOUBLE_EQ(options.support_tol_m, 0.055);
  sc.sha256 = std::string(64, 'c');
  const Plan p = onMapTop(2.03, Vec2(10, 10));  // the map's height 3 cm above the truth's
  EXPECT_TRUE(inTruth(p).empty()) << dump(inTruth(p));
  // Without --truth the digests differ; were they equal, the label would name nothing.
  const world::World truth(sc.world);
  EXPECT_TRUE(hasRule(verify::verifyPlan(sc, truth, p), "scenario"));
  Plan same = p;
  same.scenario_sha256 = sc.sha256;
  same.map_sha256.clear();
  const auto plain = verify::verifyPlan(sc, truth, same);
  EXPECT_TRUE(hasRule(plain, "roll.surface")) << dump(plain);
}

TEST_F(Truth, APlaneBeyondTheToleranceIsRefused) {
  const auto v = inTruth(onMapTop(2.07, Vec2(10, 10)));
  EXPECT_TRUE(hasRule(v, "roll.surface")) << dump(v);  // no truth surface within 5.5 cm
  options.support_tol_m = 0.08;
  EXPECT_TRUE(inTruth(onMapTop(2.07, Vec2(10, 10))).empty());
  options.support_tol_m = 0.02;
  EXPECT_TRUE(hasRule(inTruth(onMapTop(2.03, Vec2(10, 10))), "roll.surface"));
}

TEST_F(Truth, ALabelOverNoTopOfTheTruthIsRefused) {
  sc.start.position = Vec2(15, 15);
  sc.start.on = kGround;
  sc.goal.on = kGround;
  const auto v = inTruth(onMapTop(2.0, Vec2(15, 15)));  // the map saw a top where none stands
  EXPECT_TRUE(hasRule(v, "roll.surface")) << dump(v);
}

TEST_F(Truth, AFlightLandsOnTheTruthsTopUnderTheMapsLabel) {
  sc.start.position = Vec2(2, 2);
  sc.start.on = kGround;
  const Pose a = g.restingPose(kGround, 0.0, sc.start.face, sc.start.position, 0.0);
  const Pose b = g.restingPose(world::kMapSurfaceBase, 2.03, a.face, Vec2(10, 10), g.yawOf(a));
  Plan p;
  p.robot = testing::robotOf(sc, g);
  Segment f;
  f.motion = FlySegment{};
  f.fly() = testing::hop(a.center, b.center, 4.0, 3.0);
  Segment land;
  land.roll().on = world::kMapSurfaceBase;
  land.roll().steps.push_back({verify::flightDuration(f.fly()), "landing", b.face, b.center,
                               testing::canonical(b.rotation)});
  p.segments = {f, land};
  fillCosts(sc, p);
  const auto v = inTruth(p);
  EXPECT_TRUE(v.empty()) << dump(v);
  // Landed 8 cm above the truth's top: no surface of the truth there.
  p.segments[0].fly() = testing::hop(a.center, b.center + Vec3(0, 0, 0.05), 4.0, 3.0);
  p.segments[1].roll().steps[0].center.z() += 0.05;
  EXPECT_TRUE(hasRule(inTruth(p), "roll.surface")) << dump(inTruth(p));
}

TEST_F(Truth, DigestsDoNotHideTheRestOfTheCheck) {
  // A ball in the air inside the resting body: the truth's obstacle the map did not have.
  Obstacle ball;
  ball.type = ShapeType::kSphere;
  ball.center = Vec3(10, 10, 2.4);
  ball.radius = 0.1;
  sc.world.obstacles.push_back(ball);
  const auto v = inTruth(onMapTop(2.03, Vec2(10, 10)));
  EXPECT_TRUE(hasRule(v, "roll.clearance")) << dump(v);
  EXPECT_FALSE(hasRule(v, "scenario"));
  EXPECT_FALSE(hasRule(v, "map"));
}

}  // namespace
}  // namespace tensegrone
