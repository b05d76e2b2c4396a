#include "tensegrone/verify/plan_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "plan_fixtures.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

using testing::hop;
using testing::rollEast;
using testing::smallScenario;

bool hasRule(const std::vector<verify::Violation>& v, const std::string& rule) {
  return std::any_of(v.begin(), v.end(), [&](const auto& x) { return x.rule == rule; });
}

std::string dump(const std::vector<verify::Violation>& v) {
  std::string s;
  for (const auto& x : v) s += x.str() + "\n";
  return s;
}

/// Costs computed here by the formula of scenario.md, the flight's length by fine integration of
/// |v|.
void fillCosts(const Scenario& sc, Plan& plan) {
  PlanCost c;
  double climb = 0.0, end = 0.0;
  int landings = 0;
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const auto& s = plan.segments[i];
    if (s.mode() == Mode::kRoll) {
      for (std::size_t k = 1; k < s.roll().steps.size(); ++k) {
        c.roll_length_m +=
            (s.roll().steps[k].center - s.roll().steps[k - 1].center).head<2>().norm();
        ++c.rolls;
      }
      end =
          s.roll().steps.back().t + (s.roll().steps.size() > 1 ? sc.robot.tensegrity.roll_s : 0.0);
    } else {
      const double T = verify::flightDuration(s.fly());
      const int n = 200000;
      Vec3 prev = s.fly().control_points.front();
      for (int j = 1; j <= n; ++j) {
        const Vec3 p = verify::evalUniformBspline(s.fly().control_points, 3,
                                                  s.fly().knot_interval_s, T * j / n);
        c.fly_length_m += (p - prev).norm();
        climb += std::max(0.0, p.z() - prev.z());
        prev = p;
      }
      ++c.flights;
      landings += i + 1 < plan.segments.size();
      end = s.fly().t0 + T;
    }
  }
  const auto& e = sc.robot.energy;
  c.energy = e.roll_per_m * c.roll_length_m + e.fly_per_m * c.fly_length_m + e.climb_per_m * climb +
             e.takeoff * c.flights + e.landing * landings;
  c.duration_s = end;
  plan.cost = c;
}

struct Fixture : ::testing::Test {
  Scenario sc = smallScenario();
  Tensegrity g{sc.robot.tensegrity};
  Pose start() const { return g.restingPose(kGround, 0.0, sc.start.face, sc.start.position, 0.0); }
  Plan rollingPlan(int rolls) {
    Plan p;
    p.scenario = sc.name;
    p.robot = testing::robotOf(sc, g);
    Segment s;
    s.roll() = rollEast(g, start(), rolls, 0.0, sc.robot.tensegrity.roll_s);
    p.segments.push_back(s);
    fillCosts(sc, p);
    return p;
  }
  Plan flyingPlan(double dt, double top_z, const Vec3& to_xy) {
    Plan p;
    p.scenario = sc.name;
    p.robot = testing::robotOf(sc, g);
    const Pose a = start();
    const Pose b = g.restingPose(kGround, 0.0, a.face, to_xy.head<2>(), g.yawOf(a));
    Segment f;
    f.motion = FlySegment{};
    f.fly() = hop(a.center, b.center, top_z, dt);
    Segment land;
    land.roll().on = kGround;
    land.roll().steps.push_back({verify::flightDuration(f.fly()), "landing", b.face, b.center,
                                 testing::canonical(b.rotation)});
    p.segments = {f, land};
    fillCosts(sc, p);
    return p;
  }
  std::vector<verify::Violation> check(const Plan& p) const {
    return verify::verifyPlan(sc, world::World(sc.world), p);
  }
};

TEST(Bspline, UniformCubicKnownAnswersAndDerivatives) {
  const std::vector<Vec3> q = {Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, 1, 1),
                               Vec3(4, 4, 2), Vec3(6, 3, 1), Vec3(7, 7, 0)};
  const double dt = 0.5;
  // At the knot t = k dt, p = (Q_k + 4 Q_k+1 + Q_k+2) / 6, v = (Q_k+2 - Q_k) / (2 dt), a = (Q_k - 2
  // Q_k+1 + Q_k+2) / dt^2.
  for (int k = 0; k <= 2; ++k) {
    const double t = k * dt;
    EXPECT_LT(
        (verify::evalUniformBspline(q, 3, dt, t) - (q[k] + 4 * q[k + 1] + q[k + 2]) / 6).norm(),
        1e-12);
    EXPECT_LT((verify::evalUniformBspline(q, 3, dt, t, 1) - (q[k + 2] - q[k]) / (2 * dt)).norm(),
              1e-12);
    EXPECT_LT(
        (verify::evalUniformBspline(q, 3, dt, t, 2) - (q[k] - 2 * q[k + 1] + q[k + 2]) / (dt * dt))
            .norm(),
        1e-12);
  }
  for (double t : {0.1, 0.37, 0.8, 1.23}) {
    const double h = 1e-5;
    const Vec3 fd = (verify::evalUniformBspline(q, 3, dt, t + h) -
                     verify::evalUniformBspline(q, 3, dt, t - h)) /
                    (2 * h);
    EXPECT_LT((fd - verify::evalUniformBspline(q, 3, dt, t, 1)).norm(), 1e-6);
  }
}

TEST_F(Fixture, ExactRollsVerify) {
  const Plan p = rollingPlan(8);
  const auto v = check(p);
  EXPECT_TRUE(v.empty()) << dump(v);
}

TEST_F(Fixture, MovedNodeIsRejected) {
  Plan p = rollingPlan(5);
  p.segments[0].roll().steps[3].center.x() += 0.01;
  EXPECT_TRUE(hasRule(check(p), "roll.edge-fixed"));
}

TEST_F(Fixture, SwappedFaceIsRejected) {
  Plan p = rollingPlan(5);
  auto& st = p.segments[0].roll().steps[2];
  st.face = p.segments[0].roll().steps[4].face;
  const auto v = check(p);
  EXPECT_FALSE(v.empty());
  EXPECT_TRUE(hasRule(v, "roll.contact") || hasRule(v, "roll.adjacent")) << dump(v);
}

TEST_F(Fixture, ObstacleInTheRollIsRejected) {
  Plan p = rollingPlan(8);
  Obstacle post;
  post.type = ShapeType::kCylinder;
  post.center = Vec3(p.segments[0].roll().steps[4].center.x() + 0.3,
                     p.segments[0].roll().steps[4].center.y(), 0);
  post.radius = 0.05;
  post.z_min = 0;
  post.z_max = 1;
  sc.world.obstacles.push_back(post);
  const auto v = check(p);
  EXPECT_TRUE(hasRule(v, "roll.clearance") || hasRule(v, "roll.sweep")) << dump(v);
}

// A small sphere wholly inside the resting body touches no hull face: the ball shortcut must not
// hide it, and the inside test names it.
TEST_F(Fixture, ObstacleInsideTheBodyIsRejected) {
  Plan p = rollingPlan(8);
  Obstacle pebble;
  pebble.type = ShapeType::kSphere;
  pebble.center = p.segments[0].roll().steps[4].center;
  pebble.radius = 0.05;
  sc.world.obstacles.push_back(pebble);
  const auto v = check(p);
  EXPECT_TRUE(hasRule(v, "roll.clearance")) << dump(v);
  EXPECT_NE(dump(v).find("inside the body"), std::string::npos) << dump(v);
}

// docs/plan.md, map_sha256: the digest of the scenario's map file, checked like the scenario's.
TEST_F(Fixture, AMapDigestOtherThanTheScenariosIsRejected) {
  Plan p = rollingPlan(4);
  EXPECT_FALSE(hasRule(check(p), "map"));
  p.map_sha256 = std::string(64, 'a');  // the scenario names no map
  EXPECT_TRUE(hasRule(check(p), "map")) << dump(check(p));
  MapSpec m;
  m.file = "scan.xyz";
  m.sha256 = std::string(64, 'b');  // no data: the World stays analytic
  sc.world.map = m;
  EXPECT_TRUE(hasRule(check(p), "map"));
  p.map_sha256 = m.sha256;
  EXPECT_TRUE(check(p).empty()) << dump(check(p));
  p.map_sha256.clear();
  EXPECT_TRUE(hasRule(check(p), "map"));
}

TEST_F(Fixture, WrongCostsAreRejected) {
  Plan p = rollingPlan(4);
  p.cost.energy *= 1.1;
  EXPECT_TRUE(hasRule(check(p), "cost"));
  p = rollingPlan(4);
  p.cost.rolls += 1;
  EXPECT_TRUE(hasRule(check(p), "cost"));
}

TEST_F(Fixture, HopVerifies) {
  const Plan p = flyingPlan(1.5, 3.0, Vec3(6, 2, 0));
  const auto v = check(p);
  EXPECT_TRUE(v.empty()) << dump(v);
}

TEST_F(Fixture, FastHopExceedsLimits) {
  const Plan p = flyingPlan(0.3, 3.0, Vec3(6, 2, 0));
  EXPECT_TRUE(hasRule(check(p), "fly.limits"));
}

TEST_F(Fixture, LowHopOverTheBoxCollides) {
  const Plan p = flyingPlan(1.5, 2.0, Vec3(16, 16, 0));
  EXPECT_TRUE(hasRule(check(p), "fly.clearance"));
}

TEST_F(Fixture, SamplePushedOffTheCurveIsRejected) {
  Plan p = flyingPlan(1.5, 3.0, Vec3(6, 2, 0));
  p.segments[0].fly().samples[10].p.x() += 0.5;
  EXPECT_TRUE(hasRule(check(p), "fly.samples"));
}

TEST_F(Fixture, TakeoffFromAnOrdinaryFaceIsRejected) {
  sc.start.face = {0, 4, 8};
  const Plan p = flyingPlan(1.5, 3.0, Vec3(6, 2, 0));
  EXPECT_TRUE(hasRule(check(p), "fly.takeoff-face"));
}

TEST_F(Fixture, DiagonalTakeoffLeavesTheCorridor) {
  Plan p = flyingPlan(1.5, 3.0, Vec3(6, 2, 0));
  auto& f = p.segments[0].fly();
  f.control_points[3].x() += 0.5;  // climbs sideways while still near the ground
  f = hop(f.control_points[0], f.control_points.back(), 3.0, 1.5);
  f.control_points[3].x() += 0.5;
  const auto v = check(p);
  EXPECT_TRUE(hasRule(v, "fly.corridor")) << dump(v);
}

TEST_F(Fixture, GoalOutOfToleranceIsRejected) {
  sc.goal.tolerance = 0.5;
  const Plan p = rollingPlan(3);
  EXPECT_TRUE(hasRule(check(p), "goal"));
}

}  // namespace
}  // namespace tensegrone
