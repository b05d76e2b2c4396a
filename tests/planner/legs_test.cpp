// The body figures the planner hands the roadmap, against figures computed apart from the nodes.
#include "tensegrone/planner/legs.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::planner {
namespace {

/// Circumradius of the triangle abc from its sides alone: |ab| |bc| |ca| / (4 area).
double circumradius(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double area = 0.5 * (b - a).cross(c - a).norm();
  return (b - a).norm() * (c - b).norm() * (a - c).norm() / (4.0 * area);
}

TEST(BodyFigures, FootprintIsTheLargestFaceCircumradius) {
  for (const double apex : {60.0, 48.19, 45.0, 31.89}) {
    const Tensegrity t(0.8, apex);
    double want = 0.0;
    for (const FaceNodes& f : t.faces()) {
      const auto& n = t.nodesBody();
      want = std::max(want, circumradius(n[f[0]], n[f[1]], n[f[2]]));
    }
    EXPECT_NEAR(footprintRadius(t), want, 1e-12) << apex;
    EXPECT_LT(footprintRadius(t), t.boundingRadius()) << apex;
  }
}

TEST(BodyFigures, CentreHeightsOfTheStartAndGoalFaces) {
  const Tensegrity t(0.8, 45.0);
  Scenario s;
  const FaceNodes closed{0, 4, 8}, open{0, 4, 10};
  ASSERT_GE(t.faceIndex(open), 0);
  // On a plane through a face, the centre lies |n . node| above it (n the face's unit normal).
  const auto height = [&](const FaceNodes& f) {
    const auto& n = t.nodesBody();
    return std::abs((n[f[1]] - n[f[0]]).cross(n[f[2]] - n[f[0]]).normalized().dot(n[f[0]]));
  };
  ASSERT_GT(std::abs(height(closed) - height(open)), 1e-3);  // the two kinds differ

  s.goal.face_requirement = FaceRequirement::kAny;
  roadmap::BodyFigures b = bodyFigures(t, s, {8, 0, 4});  // any node order names the face
  EXPECT_DOUBLE_EQ(b.body_radius, t.nodesBody()[5].norm());
  EXPECT_DOUBLE_EQ(b.footprint_radius, footprintRadius(t));
  EXPECT_NEAR(b.start_centre_height, height(closed), 1e-12);
  EXPECT_EQ(b.goal_centre_height, b.start_centre_height);  // any face: the start face's

  s.goal.face_requirement = FaceRequirement::kFace;
  s.goal.face = open;
  b = bodyFigures(t, s, closed);
  EXPECT_NEAR(b.start_centre_height, height(closed), 1e-12);
  EXPECT_NEAR(b.goal_centre_height, height(open), 1e-12);
}

TEST(LegRegion, FollowsTheRoadmapsCorridorUnlessAMarginIsGiven) {
  Scenario sc;
  Roadmap r;
  r.region.whole_world = false;
  r.region.half_width = 40.0;  // the default corridor after a second round
  EXPECT_EQ(legRegionMargin(sc, r), 40.0);
  sc.planner.roadmap.region_margin_m = 7.0;  // a stated margin is the leg's too
  EXPECT_EQ(legRegionMargin(sc, r), 7.0);
  sc.planner.roadmap.region_margin_m = -1.0;  // the whole world asked for
  EXPECT_EQ(legRegionMargin(sc, r), 0.0);
  sc.planner.roadmap.region_margin_m = 0.0;
  r.region.whole_world = true;  // a trip across its world: the whole surface
  EXPECT_EQ(legRegionMargin(sc, r), 0.0);
}

double planarLength(const std::vector<Vec3>& poly) {
  double l = 0.0;
  for (std::size_t i = 1; i < poly.size(); ++i) l += (poly[i] - poly[i - 1]).head<2>().norm();
  return l;
}

TEST(RollPieces, EqualStretchesOfTheGuideEachStartingWhereTheLastEnded) {
  // An L of 60 m east then 40 m north (100 m): 40 m pieces make three of 100 / 3 m.
  const std::vector<Vec3> guide{{0, 0, 0.3}, {60, 0, 0.3}, {60, 40, 0.3}};
  const auto pieces = rollPieces(guide, 40.0);
  ASSERT_EQ(pieces.size(), 3u);
  for (const auto& p : pieces) EXPECT_NEAR(planarLength(p), 100.0 / 3.0, 1e-9);
  EXPECT_EQ(pieces.front().front(), guide.front());
  EXPECT_EQ(pieces.back().back(), guide.back());
  EXPECT_NEAR((pieces[0].back() - Vec3(100.0 / 3.0, 0, 0.3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(pieces[1].back().x(), 60.0, 1e-9);
  EXPECT_NEAR(pieces[1].back().y(), 200.0 / 3.0 - 60.0, 1e-9);
  ASSERT_EQ(pieces[1].size(), 3u);  // the corner stays a point of the piece that turns it
  EXPECT_EQ(pieces[1][1], guide[1]);
  for (std::size_t k = 1; k < pieces.size(); ++k)
    EXPECT_EQ(pieces[k].front(), pieces[k - 1].back());
}

TEST(RollPieces, ShortGuidesStayWhole) {
  const std::vector<Vec3> guide{{0, 0, 0}, {30, 0, 0}, {30, 30, 0}};  // 60 m: 1.5 pieces of 40
  EXPECT_EQ(rollPieces(guide, 40.0), std::vector<std::vector<Vec3>>{guide});
  EXPECT_EQ(rollPieces(guide, 0.0), std::vector<std::vector<Vec3>>{guide});
  EXPECT_EQ(rollPieces(guide, 39.0).size(), 2u);  // 60 > 1.5 x 39: two pieces of 30 m
}

}  // namespace
}  // namespace tensegrone::planner
