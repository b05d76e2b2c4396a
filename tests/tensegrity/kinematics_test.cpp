// Property tests of the exact roll over random roll sequences.
#include <gtest/gtest.h>

#include "tensegrone/core/random.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone {
namespace {

double maxRigidError(const Tensegrity& t, const std::array<Vec3, 12>& w) {
  double e = 0.0;
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j)
      e = std::max(e,
                   std::abs((w[i] - w[j]).norm() - (t.nodesBody()[i] - t.nodesBody()[j]).norm()));
  return e;
}

TEST(Kinematics, RandomRollSequencesStayRigidOnThePlaneAndReverse) {
  Rng rng(7);
  const double shapes[] = {45.0, 31.89, 48.19, 60.0};
  for (double apex : shapes) {
    const Tensegrity t(0.8, apex);
    for (int seq = 0; seq < 2500; ++seq) {  // 10,000 sequences over the four shapes
      const double z = rng.uniform(-1.0, 5.0);
      Pose p =
          t.restingPose(kGround, z, t.faces()[rng.uniformInt(20)],
                        Vec2(rng.uniform(-20, 20), rng.uniform(-20, 20)), rng.uniform(-kPi, kPi));
      const int len = 1 + static_cast<int>(rng.uniformInt(20));
      for (int k = 0; k < len; ++k) {
        const int from = t.faceIndex(p.face);
        const Neighbour& nb = t.neighbours(from)[rng.uniformInt(3)];
        const auto before = t.worldNodes(p);
        const Pose q = t.roll(p, nb.face);
        const auto w = t.worldNodes(q);
        ASSERT_EQ(q.face, t.faces()[nb.face]);
        ASSERT_LT(maxRigidError(t, w), 1e-9);
        for (int i = 0; i < 12; ++i) ASSERT_GE(w[i].z(), z - 1e-9);
        for (int n : q.face) ASSERT_NEAR(w[n].z(), z, 1e-9);
        for (int n : nb.edge) ASSERT_LT((w[n] - before[n]).norm(), 1e-9);  // the edge stays put
        ASSERT_NEAR(q.center.z(), z + t.centreHeight(nb.face), 1e-9);
        // Mid-roll: the body turns about the edge and never dips below the plane.
        for (double fr : {0.25, 0.5, 0.75}) {
          const auto m = t.worldNodes(t.partialRoll(p, nb.face, fr));
          for (int i = 0; i < 12; ++i) ASSERT_GE(m[i].z(), z - 1e-9);
        }
        // The reverse roll returns the start pose.
        const Pose back = t.roll(q, from);
        ASSERT_EQ(back.face, p.face);
        ASSERT_LT((back.center - p.center).norm(), 1e-9);
        ASSERT_LT(back.rotation.angularDistance(p.rotation), 1e-9);
        ASSERT_GE(q.rotation.w(), 0.0);
        p = q;
      }
    }
  }
}

TEST(Kinematics, RollTravelMatchesTheCircumcentres) {
  // Independent oracle: the new footprint's circumcentre, from the three contact nodes.
  const Tensegrity t(0.8, 45.0);
  const Pose p = t.restingPose(kGround, 0.0, {0, 4, 8}, Vec2(1, 2), 0.4);
  for (const Neighbour& nb : t.neighbours(t.faceIndex(p.face))) {
    const Pose q = t.roll(p, nb.face);
    const auto w = t.worldNodes(q);
    const Vec2 a = w[q.face[0]].head<2>(), b = w[q.face[1]].head<2>(), c = w[q.face[2]].head<2>();
    const double d =
        2.0 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
    const Vec2 cc((a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) +
                   c.squaredNorm() * (a.y() - b.y())) /
                      d,
                  (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) +
                   c.squaredNorm() * (b.x() - a.x())) /
                      d);
    EXPECT_LT((cc - q.center.head<2>()).norm(), 1e-12);
    EXPECT_NEAR((q.center - p.center).head<2>().norm(),
                t.findRoll(t.faceIndex(p.face), nb.face)->travel, 1e-12);
  }
}

}  // namespace
}  // namespace tensegrone
