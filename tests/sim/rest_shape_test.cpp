// The rest shape holds: the force-density members balance every node of the rigid shape, and the
// simulated body settles in the rigid model's resting pose (docs/sim.md, Rest shape).
#include <gtest/gtest.h>

#include <cmath>

#include "tensegrone/sim/body.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/rest_shape.hpp"

namespace tensegrone::sim {
namespace {

WorldSpec flatWorld() {
  WorldSpec w;
  w.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
  return w;
}

// Oracle: the net member force at every node, from the geometry's node positions (no symmetry).
double worstNodeResidual(const Tensegrity& body, const RestShape& r) {
  const auto& x = body.nodesBody();
  double worst = 0.0;
  for (int i = 0; i < Tensegrity::kNodes; ++i) {
    Vec3 f = Vec3::Zero();
    const auto pull = [&](int a, int b, double force) {  // force > 0: tension, toward the other end
      if (a == i) f += force * (x[b] - x[a]).normalized();
      if (b == i) f += force * (x[a] - x[b]).normalized();
    };
    for (const Edge& e : Tensegrity::cables()) pull(e[0], e[1], r.cable_tension);
    for (const Edge& e : Tensegrity::virtualEdges()) pull(e[0], e[1], r.virtual_force);
    for (const Edge& e : Tensegrity::rods()) pull(e[0], e[1], -r.rod_compression);
    worst = std::max(worst, f.norm());
  }
  return worst;
}

TEST(RestShape, MembersBalanceEveryNode) {
  const PhysicsSpec p = physicsDefaults(0.8);
  for (double apex : {31.89, 45.0, 48.19, 55.0}) {
    const Tensegrity body(0.8, apex);
    const RestShape r = restShape(body, p);
    EXPECT_LT(worstNodeResidual(body, r), 1e-9 * r.cable_tension) << apex;
    EXPECT_GT(r.rod_compression, 0.0);
  }
  // Virtual edges: in tension below 48.19°, none there (2s = L/2), struts above.
  EXPECT_GT(restShape(Tensegrity(0.8, 31.89), p).virtual_force, 0.0);
  EXPECT_GT(restShape(Tensegrity(0.8, 45.0), p).virtual_force, 0.0);
  EXPECT_LT(restShape(Tensegrity(0.8, 55.0), p).virtual_force, 0.0);
  const Tensegrity eq(
      0.8, 2.0 * std::asin(0.25 / std::sqrt(0.25 * 0.25 + 0.5 * 0.5 + 0.25 * 0.25)) * 180.0 / M_PI);
  EXPECT_NEAR(eq.rodOffset() * 2.0 / 0.8, 0.5, 1e-12);
  EXPECT_FALSE(restShape(eq, p).virtual_members);
}

struct Settled {
  MeasuredPose pose;
  double seconds = 0.0;
};

Settled settle(const Tensegrity& body, const PhysicsSpec& p, FaceNodes face, double yaw_deg,
               double seconds) {
  const WorldSpec ws = flatWorld();
  const world::World world(ws);
  SimBody sim(ws, body, p);
  sim.place(body.restingPose(kGround, 0.0, face, Vec2(0.3, -0.2), yaw_deg * M_PI / 180.0));
  while (sim.time() < seconds) sim.step();
  const BodyObserver obs(body, world, p.rod_radius_m, 0.02 * body.rodLength());
  return {obs.measure(sim.nodes(), sim.time()), sim.time()};
}

// The settled shape against the rigid model (docs/tensegrity.md heights): face, centre height on
// the face (plus the end caps' radius), centre position and yaw; tolerances as docs/sim.md states.
TEST(RestShape, SettlesInTheRigidRestingPose) {
  const double L = 0.8;
  const PhysicsSpec p = physicsDefaults(L);
  struct Case {
    double apex;
    double closed_height;  // docs/tensegrity.md, centre height on a closed face, in L
  };
  for (const Case c : {Case{31.89, 0.3874}, Case{45.0, 0.4241}, Case{48.19, 0.4330}}) {
    const Tensegrity body(L, c.apex);
    for (const FaceNodes face : {FaceNodes{0, 4, 8}, FaceNodes{0, 4, 10}, FaceNodes{0, 9, 10}}) {
      const Settled s = settle(body, p, face, 30.0, 1.5);
      const double rigid = body.centreHeight(body.faceIndex(face)) + p.rod_radius_m;
      ASSERT_TRUE(s.pose.face_known) << c.apex;
      EXPECT_EQ(s.pose.face, face) << c.apex;
      // The cables sag under the body's weight: lower than the rigid body by up to 3 % of L.
      EXPECT_LT(s.pose.center.z(), rigid) << c.apex << " " << face[1];
      EXPECT_GT(s.pose.center.z(), rigid - 0.03 * L) << c.apex << " " << face[1];
      // An open face deforms unevenly: the centre shifts by up to 4 % of L in the plane.
      EXPECT_LT((s.pose.center.head<2>() - Vec2(0.3, -0.2)).norm(), 0.04 * L) << c.apex;
      EXPECT_LT(angleDiffDeg(s.pose.yaw_deg, 30.0), 2.0) << c.apex;
      if (face == FaceNodes{0, 4, 8}) {
        EXPECT_NEAR(body.centreHeight(body.faceIndex(face)), c.closed_height * L, 1e-4 * L);
      }
      std::printf("apex %.2f face %d %d %d: centre z %.4f (rigid %.4f), xy %.4f %.4f, yaw %.3f\n",
                  c.apex, face[0], face[1], face[2], s.pose.center.z(), rigid, s.pose.center.x(),
                  s.pose.center.y(), s.pose.yaw_deg);
    }
  }
}

}  // namespace
}  // namespace tensegrone::sim
