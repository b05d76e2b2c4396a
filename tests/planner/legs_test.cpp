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

}  // namespace
}  // namespace tensegrone::planner
