// The caller's stop flag (sim::RunSettings::stop) ends a closed-loop run with StopRequested at its
// first measurement; lowered, the same run executes (tests/sim/stop_test.cpp: open loop).
#include <gtest/gtest.h>

#include "tensegrone/execute/executive.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::execute {
namespace {

TEST(ClosedLoopStop, ARaisedFlagEndsTheRunAtOnce) {
  const Tensegrity body(0.8, 45.0);
  Scenario sc;
  sc.world.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
  const Pose p0 = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(0.5, 0.5), 0.3);
  sc.goal.position = p0.center;
  sc.goal.tolerance = 0.3;
  Plan plan;
  RollSegment seg;
  RollStep s;
  s.primitive = "start";
  s.face = p0.face;
  s.center = p0.center;
  s.rotation = p0.rotation;
  seg.steps = {s};
  plan.segments.push_back(seg);
  std::atomic<bool> stop{true};
  sim::RunSettings rs;
  rs.physics = physicsDefaults(0.8);
  rs.stop = &stop;
  EXPECT_THROW(runClosedLoop(sc, plan, GaitTable{}, rs, {}), sim::StopRequested);
  stop = false;
  const ClosedLoopRun r = runClosedLoop(sc, plan, GaitTable{}, rs, {});
  EXPECT_GT(r.trace.steps, 0);
}

}  // namespace
}  // namespace tensegrone::execute
