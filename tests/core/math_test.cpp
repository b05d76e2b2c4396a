#include "tensegrone/core/math.hpp"

#include <gtest/gtest.h>

#include "tensegrone/core/scenario.hpp"

namespace tensegrone {
namespace {

TEST(Math, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrapAngle(-2 * kPi - 0.25), -0.25, 1e-12);
}

TEST(Math, CanonicalFaceIsAscendingForEveryOrder) {
  FaceNodes f{3, 7, 11};
  do {
    EXPECT_EQ(canonicalFace(f), (FaceNodes{3, 7, 11})) << f[0] << " " << f[1] << " " << f[2];
  } while (std::next_permutation(f.begin(), f.end()));
  EXPECT_EQ(canonicalFace({5, 0, 5}), (FaceNodes{0, 5, 5}));  // a repeated node is kept
}

TEST(SourceMap, FindsNearestAncestor) {
  SourceMap m;
  m.marks["world.obstacles[3]"] = {14, 7};
  m.marks["world"] = {2, 1};
  EXPECT_EQ(m.find("world.obstacles[3].size[1]"), std::make_pair(14, 7));
  EXPECT_EQ(m.find("world.bounds"), std::make_pair(2, 1));
  EXPECT_EQ(m.find("goal"), std::make_pair(0, 0));
}

}  // namespace
}  // namespace tensegrone
