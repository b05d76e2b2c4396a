// A prism's outline (docs/scenario.md): a simple polygon, convex or not, either orientation,
// with non-zero area; each refusal names what is wrong.
#include "tensegrone/verify/detail/polygon_check.hpp"

#include <gtest/gtest.h>

namespace tensegrone::verify {
namespace {

TEST(PolygonCheck, SimplePolygonsPass) {
  EXPECT_EQ(polygonProblem({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), "");
  EXPECT_EQ(polygonProblem({{0, 0}, {0, 2}, {2, 2}, {2, 0}}), "");          // clockwise
  EXPECT_EQ(polygonProblem({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}), "");  // concave
}

TEST(PolygonCheck, EachFaultIsNamed) {
  EXPECT_EQ(polygonProblem({{0, 0}, {1, 0}, {1, 0}, {0, 1}}),
            "degenerate polygon: vertex 2 repeats vertex 1");
  EXPECT_EQ(polygonProblem({{0, 0}, {1, 1}, {3, 3}}),
            "degenerate polygon: all its vertices lie on one line");
  EXPECT_EQ(polygonProblem({{0, 0}, {2, 2}, {2, 0}, {0, 2}}),
            "self-intersecting polygon: edges 0 and 2 meet");
  EXPECT_EQ(polygonProblem({{0, 0}, {2, 0}, {1, 0}, {1, 1}}),
            "self-intersecting polygon: edges 0 and 1 overlap");
}

}  // namespace
}  // namespace tensegrone::verify
