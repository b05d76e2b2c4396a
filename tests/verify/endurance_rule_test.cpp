// The `roll.max_roll_s` rule (docs/verify.md): a hand-built plan of 7 geometric rolls of 1.5 s
// rolls for 10.5 s, so a limit of 10 s is broken and one of 10.5 s is not.
#include <gtest/gtest.h>

#include <algorithm>

#include "plan_fixtures.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

std::vector<verify::Violation> endurance(const Scenario& sc, const Plan& plan) {
  std::vector<verify::Violation> v = verify::verifyPlan(sc, world::World(sc.world), plan);
  v.erase(
      std::remove_if(v.begin(), v.end(), [](const auto& x) { return x.rule != "roll.max_roll_s"; }),
      v.end());
  return v;
}

TEST(EnduranceRule, RollingTimeAgainstMaxRoll) {
  Scenario sc = testing::smallScenario();
  sc.robot.tensegrity.roll_s = 1.5;
  const Tensegrity g(sc.robot.tensegrity);
  Plan plan;
  plan.scenario = sc.name;
  plan.robot = testing::robotOf(sc, g);
  Segment s;
  // 3 rolls, then 4 more in a second segment on the same ground: 7 rolls, 10.5 s by hand.
  const Pose start = g.restingPose(kGround, 0.0, sc.start.face, sc.start.position, 0.0);
  s.roll() = testing::rollEast(g, start, 3, 0.0, 1.5);
  const RollStep& last = s.roll().steps.back();
  const Pose mid{kGround, last.face, last.center, last.rotation};
  Segment s2;
  s2.roll() = testing::rollEast(g, mid, 4, 4.5, 1.5);
  plan.segments = {s, s2};

  EXPECT_TRUE(endurance(sc, plan).empty());  // no limit set
  sc.robot.energy.max_roll_s = 10.5;
  EXPECT_TRUE(endurance(sc, plan).empty());
  sc.robot.energy.max_roll_s = 10.0;
  const auto v = endurance(sc, plan);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message, "rolls last 10.5 s in all, more than max_roll_s (10 s)");
}

}  // namespace
}  // namespace tensegrone
