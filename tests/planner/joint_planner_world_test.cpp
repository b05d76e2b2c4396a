// A JointPlanner handed a World its caller built plans as one that builds its own.
#include <gtest/gtest.h>

#include <string>

#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::planner {
namespace {

std::string withoutTimings(Plan p) {
  p.timing = PlanTiming{};
  return io::writePlanJson(p);
}

TEST(JointPlannerWorld, APreparedWorldGivesTheSamePlan) {
  for (const char* name : {"default", "air_only"}) {
    const Scenario sc =
        io::readScenarioFile(std::string(TENSEGRONE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const PlanOutcome own = JointPlanner(sc).plan(Termination());
    world::World world(sc.world);
    const std::size_t obstacles = world.shapes().size();
    const JointPlanner jp(sc, std::move(world), 12.5);
    EXPECT_EQ(jp.world().shapes().size(), obstacles) << name;
    const PlanOutcome handed = jp.plan(Termination());
    ASSERT_TRUE(own.solved() && handed.solved()) << name << ": " << own.reason << handed.reason;
    EXPECT_EQ(withoutTimings(handed.plan), withoutTimings(own.plan)) << name;
    EXPECT_GE(handed.plan.timing.world, 12.5) << name;  // the caller's figure counts
    EXPECT_LT(handed.plan.timing.world, 12.5 + 1e3) << name;
  }
}

}  // namespace
}  // namespace tensegrone::planner
