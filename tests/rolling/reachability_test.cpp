// The proof of no plan (rolling/reachability.hpp) on a slot between two tall walls: a slot narrower
// than every resting pose of the body (brute force over faces and headings) is proven closed,
// although the inner-ball cover field passes it; a slot the planner rolls through is not.
#include "tensegrone/rolling/reachability.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tensegrone/core/random.hpp"
#include "tensegrone/rolling/collision.hpp"
#include "tensegrone/rolling/geodesic.hpp"
#include "tensegrone/rolling/reference_search.hpp"
#include "tensegrone/rolling/rolling_planner.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

/// 8 x 4.1 m; walls x in [3, 5] leave only a slot of `width` around y = 2.05 (a row of the cover
/// field's 0.1 m cell centres) between the halves.
WorldSpec slotWorld(double width) {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(8, 4.1, 3)};
  for (const double side : {-1.0, 1.0}) {
    Obstacle o;
    o.type = ShapeType::kBox;
    const double h = 2.05 - width / 2.0;  // each wall's extent in y
    o.size = Vec3(2.0, h, 2.5);
    o.center = Vec3(4.0, 2.05 + side * (width / 2.0 + h / 2.0), 1.25);
    spec.obstacles.push_back(o);
  }
  return spec;
}

/// The narrowest extent across y of any resting pose (every face, headings every 0.05 deg).
double narrowestRestingWidth(const Tensegrity& t) {
  double best = std::numeric_limits<double>::infinity();
  for (const FaceNodes& f : t.faces())
    for (int k = 0; k < 7200; ++k) {
      const Pose p = t.restingPose(kGround, 0.0, f, Vec2::Zero(), -kPi + 2.0 * kPi * k / 7200);
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Vec3& n : t.worldNodes(p)) {
        lo = std::min(lo, n.y());
        hi = std::max(hi, n.y());
      }
      best = std::min(best, hi - lo);
    }
  return best;
}

/// The proofs end on their own (the cell budget bounds them); the clock is only a safety net, far
/// beyond what the sanitizer builds need on a loaded machine (~70 s for the widest slot).
constexpr double kSafetyNetS = 1200.0;

struct Slot {
  Tensegrity t{0.8, 45.0};
  TensegritySpec ts;
  double travel = maxRollTravel(PrimitiveLibrary::fromSpec(t, ts), t);
  ReachResult prove(double width) const {
    return proveNoPlan(slotWorld(width), t, ts.clearance, travel, Vec2(1.0, 2.05), Vec2(7.0, 2.05),
                       0.5, {}, Termination::afterSeconds(kSafetyNetS));
  }
};

TEST(ProveNoPlan, SlotNarrowerThanTheBodyIsClosedThoughTheCoverFieldPassesIt) {
  const Slot s;
  // No resting pose fits between the walls (the slot is longer than a roll's travel, so no roll
  // jumps it): 1 cm less than the narrowest pose plus the clearance on both sides.
  const ReachSettings rs;
  const double shift =
      rs.cell_m * std::sqrt(2.0) / 2.0 + s.t.boundingRadius() * deg2rad(rs.cell_deg) / 2.0;
  const double width = narrowestRestingWidth(s.t) + 2.0 * (s.ts.clearance - shift) - 0.005;
  const world::World w(slotWorld(width));
  const GeodesicField cover(w, innerRadius(s.t) + s.ts.clearance, s.t.boundingRadius(), 0.1,
                            Vec2(7.0, 2.05), 0.5);
  ASSERT_TRUE(cover.reaches(Vec2(1.0, 2.05)));  // the old oracle cannot decide this leg
  const ReachResult r = s.prove(width);
  ASSERT_EQ(r.stopped_by, StopReason::kNone);
  EXPECT_TRUE(r.no_plan);
  EXPECT_FALSE(r.connected);
  EXPECT_GT(r.dead, 0);
}

TEST(ProveNoPlan, SlotThePlannerRollsThroughIsNotClaimedClosed) {
  const Slot s;
  const double width = 2.0 * (s.t.boundingRadius() + s.ts.clearance) + 0.3;
  const world::World w(slotWorld(width));
  rolling::RollRequest req;
  req.start = s.t.restingPose(kGround, 0.0, {0, 9, 10}, Vec2(1.0, 2.05), 0.0);
  req.goal = Vec2(7.0, 2.05);
  const RollingPlanner planner(w, s.t, s.ts, RollingSettings{});
  Rng rng(3);
  const RollResult plan = planner.plan(req, rng, Termination::afterSeconds(30.0));
  ASSERT_TRUE(plan.ok()) << plan.reason;  // solvable
  const ReachResult r = s.prove(width);
  ASSERT_EQ(r.stopped_by, StopReason::kNone);
  EXPECT_FALSE(r.no_plan);
  EXPECT_TRUE(r.connected);
}

TEST(ProveNoPlan, GoalInsideAWallIsClosedAndNothingIsTestedFarFromObstacles) {
  const Slot s;
  const ReachResult inside =
      proveNoPlan(slotWorld(1.0), s.t, s.ts.clearance, s.travel, Vec2(1.0, 2.05), Vec2(4.0, 0.4),
                  0.3, {}, Termination::afterSeconds(kSafetyNetS));
  EXPECT_TRUE(inside.no_plan);
  // A start and goal in open space: met at once, no cell tested.
  const ReachResult open =
      proveNoPlan(slotWorld(1.0), s.t, s.ts.clearance, s.travel, Vec2(1.0, 2.05), Vec2(1.6, 2.05),
                  0.5, {}, Termination::afterSeconds(kSafetyNetS));
  EXPECT_TRUE(open.connected);
  EXPECT_EQ(open.tested, 0);
}

/// The step the proof rests on (reachability.hpp): a pose that keeps clearance c, moved by at most
/// the cell's shift (xy within cell * sqrt(2) / 2, heading within cell_deg / 2), is never called
/// blocked at c - shift in bounds grown by the shift. Oracle: bodyClear at the exact clearance.
TEST(ProveNoPlan, AValidPoseMovedWithinACellIsNeverCalledBlocked) {
  const Tensegrity t(0.8, 45.0);
  const double c = 0.05;
  const ReachSettings rs;
  const double half_cell = rs.cell_m * std::sqrt(2.0) / 2.0;
  const double half_turn = deg2rad(rs.cell_deg) / 2.0;
  const double shift = half_cell + t.boundingRadius() * half_turn;
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(6, 6, 3)};
  Obstacle box;
  box.size = Vec3(1.2, 0.8, 2.0);
  box.center = Vec3(2.0, 2.0, 1.0);
  box.yaw_deg = 30.0;
  Obstacle low = box;  // lower than the body: its top edge meets the body's side
  low.size = Vec3(1.0, 1.0, 0.3);
  low.center = Vec3(4.2, 1.8, 0.15);
  low.yaw_deg = 0.0;
  Obstacle cyl;
  cyl.type = ShapeType::kCylinder;
  cyl.center = Vec3(2.2, 4.2, 0.0);
  cyl.radius = 0.4;
  cyl.z_max = 2.0;
  Obstacle ball;
  ball.type = ShapeType::kSphere;
  ball.center = Vec3(4.3, 4.3, 0.5);
  ball.radius = 0.45;
  spec.obstacles = {box, low, cyl, ball};
  WorldSpec grown = spec;
  grown.bounds.min.head<2>() -= Vec2::Constant(shift);
  grown.bounds.max.head<2>() += Vec2::Constant(shift);
  const world::World w(spec), wg(grown);
  const RollingCollision exact(w, t, kGround, c), near_miss(w, t, kGround, c + shift);
  const RollingCollision reduced(wg, t, kGround, c - shift), unreduced(wg, t, kGround, c);
  Rng rng(11);
  int near = 0, unreduced_blocked = 0;
  for (int i = 0; i < 20000; ++i) {
    const FaceNodes f = t.faces()[rng.uniformInt(t.faces().size())];
    const Vec2 xy(rng.uniform(0.0, 6.0), rng.uniform(0.0, 6.0));
    const double yaw = rng.uniform(-kPi, kPi);
    if (!exact.bodyClear(t.restingPose(kGround, 0.0, f, xy, yaw))) continue;
    near += !near_miss.bodyClear(t.restingPose(kGround, 0.0, f, xy, yaw));
    const double r = half_cell * std::sqrt(rng.uniform01()), a = rng.uniform(-kPi, kPi);
    const Pose moved = t.restingPose(kGround, 0.0, f, xy + r * Vec2(std::cos(a), std::sin(a)),
                                     yaw + rng.uniform(-half_turn, half_turn));
    ASSERT_TRUE(reduced.bodyMayBeClear(moved)) << "pose " << i;
    unreduced_blocked += !unreduced.bodyMayBeClear(moved);
  }
  EXPECT_GT(near, 200);             // many poses within the shift of the clearance
  EXPECT_GT(unreduced_blocked, 0);  // without the reduction the step would be wrong
}

}  // namespace
}  // namespace tensegrone::rolling
