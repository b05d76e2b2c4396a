// The caller's stop flag (sim::RunSettings::stop, GaitSearchSettings::stop): a raised flag ends a
// run and a gait search (tests/execute/stop_test.cpp: a closed-loop run) with StopRequested, before
// any simulated second.
#include <gtest/gtest.h>

#include "tensegrone/sim/gait.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {
namespace {

Plan oneRollPlan(const Tensegrity& body) {
  const Pose p0 = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(0.5, 0.5), 0.3);
  const Pose p1 = body.roll(p0, body.faceIndex({0, 4, 8}));
  Plan plan;
  RollSegment seg;
  for (const Pose& p : {p0, p1}) {
    RollStep s;
    s.face = p.face;
    s.center = p.center;
    s.rotation = p.rotation;
    seg.steps.push_back(s);
  }
  plan.segments.push_back(seg);
  return plan;
}

struct Stop : ::testing::Test {
  Scenario sc;
  Tensegrity body{0.8, 45.0};
  GaitTable gait;
  RunSettings rs;
  std::atomic<bool> stop{true};
  Stop() {
    sc.world.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
    GaitRoll g;
    g.from = {0, 4, 10};
    g.to = {0, 4, 8};
    g.cables = {0};
    g.rest_change_m = {-0.45 * body.cableLength()};
    g.timeout_s = 6.0;
    gait.rolls = {g};
    rs.physics = physicsDefaults(0.8);
  }
};

TEST_F(Stop, ARaisedFlagEndsARunAtOnce) {
  rs.stop = &stop;
  EXPECT_THROW(runPlan(sc, oneRollPlan(body), gait, rs), StopRequested);
  // Lowered, the same run executes.
  stop = false;
  const RunTrace t = runPlan(sc, oneRollPlan(body), gait, rs);
  EXPECT_EQ(t.rolls.size(), 1u);
}

TEST_F(Stop, ARaisedFlagEndsAGaitSearch) {
  GaitSearchSettings gs;
  gs.stop = &stop;
  GaitSearch search(body, rs.physics, 1, gs);
  EXPECT_THROW(search.search(0, {}), StopRequested);
  EXPECT_THROW(findGait(sc, rs.physics, 1, gs), StopRequested);
}

}  // namespace
}  // namespace tensegrone::sim
