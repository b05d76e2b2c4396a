// The body's hull faces against a brute-force convex hull of the node positions of
// docs/scenario.md's robot, with the nodes built here from the apex angle (a triple is a hull face
// when every other node lies strictly on one side of its plane).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone {
namespace {

std::vector<Vec3> nodes(double rod_length, double apex_deg) {
  // sin(apex/2) = s / c with c^2 = (h-s)^2 + h^2 + s^2: solve for s by bisection.
  const double h = rod_length / 2;
  double lo = 0.0, hi = h;
  for (int i = 0; i < 200; ++i) {
    const double s = 0.5 * (lo + hi);
    const double c = std::sqrt((h - s) * (h - s) + h * h + s * s);
    (s / c < std::sin(deg2rad(apex_deg / 2)) ? lo : hi) = s;
  }
  const double s = lo;
  return {{s, 0, -h}, {s, 0, h},   {0, h, s},  {0, -h, s},  {h, s, 0},  {-h, s, 0},
          {-s, 0, h}, {-s, 0, -h}, {0, h, -s}, {0, -h, -s}, {h, -s, 0}, {-h, -s, 0}};
}

std::set<FaceNodes> bruteForceHull(const std::vector<Vec3>& p) {
  std::set<FaceNodes> faces;
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      for (int c = b + 1; c < 12; ++c) {
        const Vec3 n = (p[b] - p[a]).cross(p[c] - p[a]);
        int above = 0, below = 0;
        for (int k = 0; k < 12; ++k) {
          if (k == a || k == b || k == c) continue;
          const double d = n.dot(p[k] - p[a]);
          above += d > 1e-9;
          below += d < -1e-9;
        }
        if (above + below == 9 && (above == 0 || below == 0)) faces.insert({a, b, c});
      }
  return faces;
}

TEST(HullFaces, TableMatchesBruteForceHull) {
  for (double apex : {45.0, 31.89, 48.19, 59.0}) {
    const std::set<FaceNodes> expected = bruteForceHull(nodes(0.8, apex));
    const std::vector<FaceNodes> faces = Tensegrity(0.8, apex).faces();
    const std::set<FaceNodes> table(faces.begin(), faces.end());
    EXPECT_EQ(expected.size(), 20u) << apex;
    EXPECT_EQ(table, expected) << apex;
  }
}

TEST(HullFaces, AnyOrderIsAccepted) {
  const Tensegrity t;
  EXPECT_EQ(t.faceIndex({10, 0, 9}), t.faceIndex({0, 9, 10}));
  EXPECT_GE(t.faceIndex({11, 9, 7}), 0);
  EXPECT_LT(t.faceIndex({0, 1, 2}), 0);
  EXPECT_LT(t.faceIndex({0, 4, 4}), 0);
}

}  // namespace
}  // namespace tensegrone
