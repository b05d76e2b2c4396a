// The executive's leg repair on a damaged body: the rolls it lost are out of every search of the
// rolling planner (stage 1's controls and the fallbacks' roll-by-roll searches), so a repair is
// found around them and never commands one.
#include "tensegrone/execute/detail/repair.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tensegrone/world/world.hpp"

namespace tensegrone::execute::detail {
namespace {

// A command for every directed roll (the repairer reads only which rolls have one).
GaitTable everyRoll(const Tensegrity& body) {
  GaitTable g;
  for (const Roll& r : body.rolls()) {
    GaitRoll c;
    c.from = sortedFace(body.faces()[r.from]);
    c.to = sortedFace(body.faces()[r.to]);
    c.cables = {0};
    c.rest_change_m = {-0.1};
    c.verified = true;
    g.rolls.push_back(c);
  }
  return g;
}

TEST(Repairer, ALegRepairNeverCommandsALostRoll) {
  Scenario sc;
  sc.world.bounds = Aabb{Vec3(-1, -1, 0), Vec3(9, 9, 5)};
  sc.robot.tensegrity.rod_length = 0.8;
  sc.planner.rolling.sst_iterations = 2;  // stage 1 gives up: the fallbacks plan
  const Tensegrity body(sc.robot.tensegrity);
  const GaitTable gait = everyRoll(body);
  LegRequest q;
  q.start = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(1, 1), 0.3);
  q.goal = Vec2(6, 5);
  q.tolerance = 0.3;
  Repairer intact(sc, gait, 1, false);
  const Repair first = intact.leg(q, 0.0);
  ASSERT_TRUE(first.ok) << first.change;
  // Lose the first three rolls the intact body's repair makes.
  std::vector<RollKey> lost;
  for (std::size_t k = 1; k < first.steps.size() && lost.size() < 3; ++k)
    lost.push_back({first.steps[k - 1].face, first.steps[k].face});
  Repairer damaged(sc, gait, 1, false);
  for (const RollKey& k : lost) damaged.loseRoll(k);
  const Repair r = damaged.leg(q, 0.0);
  ASSERT_TRUE(r.ok) << r.change;
  ASSERT_GE(r.steps.size(), 2u);
  EXPECT_LE((r.steps.back().center.head<2>() - q.goal).norm(), q.tolerance + 1e-9);
  for (std::size_t k = 1; k < r.steps.size(); ++k) {
    const RollKey roll{r.steps[k - 1].face, r.steps[k].face};
    EXPECT_EQ(std::count(lost.begin(), lost.end(), roll), 0)
        << faceText(roll.first) << "->" << faceText(roll.second) << " was lost";
  }
}

}  // namespace
}  // namespace tensegrone::execute::detail
