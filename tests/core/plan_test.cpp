// A plan's segment is a roll or a flight, never both (core/plan.hpp, docs/plan.md).
#include "tensegrone/core/plan.hpp"

#include <gtest/gtest.h>

#include <variant>

namespace tensegrone {
namespace {

TEST(Segment, HoldsExactlyOneMotionAndSaysWhich) {
  const Segment none;
  EXPECT_EQ(none.mode(), Mode::kRoll);
  EXPECT_TRUE(none.roll().steps.empty());

  RollSegment roll;
  roll.on = 3;
  roll.steps.resize(2);
  const Segment r(roll);
  EXPECT_EQ(r.mode(), Mode::kRoll);
  EXPECT_EQ(r.roll().on, 3);
  EXPECT_THROW((void)r.fly(), std::bad_variant_access);

  FlySegment fly;
  fly.t0 = 4.5;
  fly.control_points.assign(5, Vec3::Zero());
  Segment f(fly);
  EXPECT_EQ(f.mode(), Mode::kFly);
  EXPECT_DOUBLE_EQ(f.fly().t0, 4.5);
  EXPECT_THROW((void)f.roll(), std::bad_variant_access);

  f = Segment(roll);  // a segment changes kind only as a whole
  EXPECT_EQ(f.mode(), Mode::kRoll);
  EXPECT_EQ(f.roll().steps.size(), 2u);
}

TEST(PlannerStatus, OnlyExactAndApproximateCarryAPath) {
  EXPECT_TRUE(hasSolution(PlannerStatus::kExactSolution));
  EXPECT_TRUE(hasSolution(PlannerStatus::kApproximateSolution));
  EXPECT_FALSE(hasSolution(PlannerStatus::kNoSolution));
  EXPECT_FALSE(hasSolution(PlannerStatus::kTimeout));
}

}  // namespace
}  // namespace tensegrone
