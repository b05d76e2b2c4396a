// The rolling collision model against brute-force sampling of the hull's surface.
#include "tensegrone/rolling/collision.hpp"

#include <gtest/gtest.h>

#include "tensegrone/core/random.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

//  y 10 +--------------------------+
//       |        (sphere z 0.4)    |
//       |   [box]      (cyl)       |
//       |                          |
//     0 +--------------------------+ x 10
world::World testWorld() {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(10, 10, 4)};
  Obstacle box;
  box.type = ShapeType::kBox;
  box.center = Vec3(3, 5, 0.5);
  box.size = Vec3(2, 1, 1);
  box.yaw_deg = 30;
  box.top_rollable = true;
  Obstacle cyl;
  cyl.type = ShapeType::kCylinder;
  cyl.center = Vec3(6, 5, 0);
  cyl.radius = 0.4;
  cyl.z_min = 0;
  cyl.z_max = 2;
  Obstacle sph;
  sph.type = ShapeType::kSphere;
  sph.center = Vec3(5, 7.5, 0.4);
  sph.radius = 0.15;  // small enough to sit inside the body
  spec.obstacles = {box, cyl, sph};
  return world::World(spec);
}

/// Smallest obstacle distance over a dense sample of the hull's surface (about 8 mm spacing) and a
/// coarser one of its inside (shells toward the centre): an obstacle inside the body is a
/// collision.
double bruteForceClearance(const world::World& w, const Tensegrity& t, const Pose& p,
                           SurfaceId ignore, int m = 60) {
  const auto n = t.worldNodes(p);
  Vec3 c = Vec3::Zero();
  for (const Vec3& q : n) c += q / double(n.size());
  double best = 1e9;
  for (const FaceNodes& f : t.faces()) {
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const Vec3 q =
            n[f[0]] + (n[f[1]] - n[f[0]]) * (double(i) / m) + (n[f[2]] - n[f[0]]) * (double(j) / m);
        best = std::min(best, w.signedDistance(q, ignore));
        if (i % 3 == 0 && j % 3 == 0)
          for (double s : {0.2, 0.4, 0.6, 0.8})
            best = std::min(best, std::max(0.0, w.signedDistance(c + s * (q - c), ignore)));
      }
  }
  return best;
}

TEST(Collision, RestingPosesAgreeWithBruteForce) {
  const world::World w = testWorld();
  const Tensegrity t(0.8, 45.0);
  const RollingCollision c(w, t, kGround, 0.05);
  Rng rng(11);
  int clear = 0, blocked = 0;
  for (int i = 0; i < 60; ++i) {
    // Named draws: argument order is unspecified (these are gcc's, on every compiler).
    const double y = rng.uniform(3.5, 8.5), x = rng.uniform(1.5, 7.5);
    const double yaw = rng.uniform(-kPi, kPi);
    const Pose p = t.restingPose(kGround, 0.0, t.faces()[rng.uniformInt(20)], Vec2(x, y), yaw);
    const double truth = bruteForceClearance(w, t, p, kGround);
    const bool ok = c.bodyClear(p);
    if (ok) {
      EXPECT_GE(truth, 0.05 - 1e-3) << i;  // sampling finds no point closer
      ++clear;
    } else {
      ++blocked;
    }
    // Conservative by at most the leaf size of the subdivision (and never for far poses).
    if (truth >= 0.05 + 0.03) {
      EXPECT_TRUE(ok) << i << " truth " << truth;
    }
  }
  EXPECT_GT(clear, 10);
  EXPECT_GT(blocked, 10);
}

TEST(Collision, ObstacleInsideTheBodyIsFound) {
  const world::World w = testWorld();
  const Tensegrity t(0.8, 45.0);
  const RollingCollision c(w, t, kGround, 0.05);
  // The sphere (r 0.15 at z 0.4) sits at the centre of a body resting at (5, 7.5): no face meets
  // it.
  const Pose p = t.restingPose(kGround, 0.0, {0, 4, 8}, Vec2(5, 7.5), 0.0);
  EXPECT_GT(bruteForceClearance(w, t, p, kGround), 0.05);
  EXPECT_FALSE(c.bodyClear(p));
}

TEST(Collision, BoundsAndSupport) {
  const world::World w = testWorld();
  const Tensegrity t(0.8, 45.0);
  const RollingCollision ground(w, t, kGround, 0.05);
  EXPECT_TRUE(ground.poseValid(t.restingPose(kGround, 0, {0, 4, 8}, Vec2(8, 2), 0)));
  EXPECT_FALSE(ground.poseValid(t.restingPose(kGround, 0, {0, 4, 8}, Vec2(0.2, 2), 0)));
  const SurfaceId top = w.surfaceOfObstacle(0);
  ASSERT_EQ(top, 0);
  const RollingCollision on_top(w, t, top, 0.05);
  EXPECT_DOUBLE_EQ(on_top.height(), 1.0);
  const Pose centre = t.restingPose(top, 1.0, {0, 4, 8}, Vec2(3, 5), 0.0);
  EXPECT_TRUE(on_top.poseValid(centre));   // the support itself is not an obstacle
  EXPECT_FALSE(ground.bodyClear(centre));  // but it is for a body on the ground
  // Near the top's edge, some rolls leave the footprint: compare with the yawed rectangle.
  const double c30 = std::cos(deg2rad(30)), s30 = std::sin(deg2rad(30));
  auto onTop = [&](const Pose& q) {
    for (int n : q.face) {
      const Vec2 d = t.worldNodes(q)[n].head<2>() - Vec2(3, 5);
      if (std::abs(c30 * d.x() + s30 * d.y()) > 1.0 || std::abs(-s30 * d.x() + c30 * d.y()) > 0.5)
        return false;
    }
    return true;
  };
  int off = 0, valid = 0;
  for (double along = 0.4; along <= 0.8; along += 0.1)
    for (double yaw = -3.0; yaw < 3.0; yaw += 0.5) {
      const Pose edge =
          t.restingPose(top, 1.0, {0, 4, 8}, Vec2(3.0 + along * c30, 5.0 + along * s30), yaw);
      EXPECT_EQ(on_top.supported(edge), onTop(edge));
      if (!on_top.poseValid(edge)) continue;
      ++valid;
      for (const Neighbour& nb : t.neighbours(t.faceIndex(edge.face))) {
        const bool on = onTop(t.roll(edge, nb.face));
        EXPECT_EQ(on_top.rollValid(edge, nb.face), on);
        off += !on;
      }
    }
  EXPECT_GT(valid, 10);
  EXPECT_GT(off, 0);
}

TEST(Collision, SweptRollsAgreeWithBruteForce) {
  const world::World w = testWorld();
  const Tensegrity t(0.8, 45.0);
  const RollingCollision c(w, t, kGround, 0.05);
  Rng rng(5);
  int ok_count = 0, end_clear_but_swept_blocked = 0;
  for (int i = 0; i < 40; ++i) {
    const double y = rng.uniform(3.6, 6.4), x = rng.uniform(4.6, 7.4);  // gcc's order, named
    const double yaw = rng.uniform(-kPi, kPi);
    const Pose p = t.restingPose(kGround, 0.0, t.faces()[rng.uniformInt(20)], Vec2(x, y), yaw);
    if (!c.poseValid(p)) continue;
    const int to = t.neighbours(t.faceIndex(p.face))[rng.uniformInt(3)].face;
    double truth = 1e9;
    for (int k = 0; k <= 20; ++k)
      truth =
          std::min(truth, bruteForceClearance(w, t, t.partialRoll(p, to, k / 20.0), kGround, 30));
    const bool ok = c.rollValid(p, to);
    if (ok) {
      EXPECT_GE(truth, 0.05 - 2e-3) << i;
      ++ok_count;
    }
    if (truth >= 0.05 + 0.03) {
      EXPECT_TRUE(ok) << i;
    }
    const Pose end = t.roll(p, to);
    if (!ok && c.poseValid(end) && truth < 0.05) ++end_clear_but_swept_blocked;
  }
  EXPECT_GT(ok_count, 5);
  RecordProperty("end_clear_but_swept_blocked", end_clear_but_swept_blocked);
}

}  // namespace
}  // namespace tensegrone::rolling
