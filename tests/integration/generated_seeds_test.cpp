// 200 generated scenarios across the suites (docs/suites.md): every returned plan verifies, every
// failure says why.
#include <gtest/gtest.h>

#include <string>

#include "tensegrone/generate/generate.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

struct SeedBlock {
  const char* family;
  int first_seed;
};

constexpr int kSeedsPerBlock = 10;

std::string blockName(const testing::TestParamInfo<SeedBlock>& info) {
  std::string name = info.param.family;
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name + "_" + std::to_string(info.param.first_seed);
}

class GeneratedSeeds : public testing::TestWithParam<SeedBlock> {};

// Budgets only, no deadline: the same seed gives the same outcome on any machine and under
// sanitizers.
TEST_P(GeneratedSeeds, EveryPlanVerifiesEveryFailureHasAReason) {
  const SeedBlock block = GetParam();
  int solved = 0;
  for (int seed = block.first_seed; seed < block.first_seed + kSeedsPerBlock; ++seed) {
    SCOPED_TRACE(std::string(block.family) + " seed " + std::to_string(seed));
    const generate::Generated g = generate::generateScenario(block.family, seed);
    const planner::PlanOutcome out = planner::JointPlanner(g.scenario).plan(Termination());
    if (!out.solved()) {
      EXPECT_FALSE(out.reason.empty());
      continue;
    }
    ++solved;
    const world::World w(g.scenario.world);
    std::string violations;
    for (const auto& v : verify::verifyPlan(g.scenario, w, out.plan)) violations += v.str() + "\n";
    EXPECT_EQ(violations, "");
  }
  // Every generated scenario carries a witness that a plan exists: a miss is a planner defect.
  EXPECT_EQ(solved, kSeedsPerBlock);
}

std::vector<SeedBlock> seedBlocks() {
  std::vector<SeedBlock> blocks;
  for (const char* family : {"forest", "city", "wall", "plateau", "scale-10"}) {
    for (int first = 1; first <= 40; first += kSeedsPerBlock) blocks.push_back({family, first});
  }
  return blocks;
}

INSTANTIATE_TEST_SUITE_P(Suites, GeneratedSeeds, testing::ValuesIn(seedBlocks()), blockName);

}  // namespace
}  // namespace tensegrone
