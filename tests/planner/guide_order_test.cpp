// The joint planner follows a guide path only once: a path with the legs of one already followed
// (the joint graph's cheapest often only rolls and is the ground graph's cheapest too) is skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/planner/joint_planner.hpp"

namespace tensegrone::planner {
namespace {

bool sameLegs(const GuidePath& a, const GuidePath& b) {
  if (a.legs.size() != b.legs.size()) return false;
  for (std::size_t i = 0; i < a.legs.size(); ++i)
    if (a.legs[i].mode != b.legs[i].mode || a.legs[i].surface != b.legs[i].surface ||
        a.legs[i].polyline != b.legs[i].polyline)
      return false;
  return true;
}

TEST(GuideOrder, APathWithTheLegsOfAFollowedOneIsSkipped) {
  const Scenario sc =
      io::readScenarioFile(std::string(TENSEGRONE_SOURCE_DIR) + "/scenarios/paper_fig9.yaml");
  const PlanOutcome out = JointPlanner(sc).plan(Termination());
  ASSERT_TRUE(out.solved()) << out.reason;
  const std::vector<GuidePath>& guides = out.roadmap.guide_paths;
  std::vector<int> followed;
  int skipped = 0;
  for (const std::string& a : out.plan.attempts) {
    int g = -1, twin = -1;
    if (std::sscanf(a.c_str(), "skipped guide path %d: the legs of guide path %d", &g, &twin) ==
        2) {
      ++skipped;
      ASSERT_LT(static_cast<std::size_t>(g), guides.size());
      EXPECT_TRUE(sameLegs(guides[g], guides[twin])) << a;
      EXPECT_NE(std::find(followed.begin(), followed.end(), twin), followed.end()) << a;
    } else if (std::sscanf(a.c_str(), "guide path %d (", &g) == 1) {
      for (const int f : followed) EXPECT_FALSE(sameLegs(guides[f], guides[g])) << a;
      followed.push_back(g);
    }
  }
  EXPECT_GE(skipped, 1);  // this scenario's roadmap has such twins
  EXPECT_GE(followed.size(), 2u);
}

}  // namespace
}  // namespace tensegrone::planner
