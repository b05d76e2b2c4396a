// The world in MuJoCo: a non-convex prism split into convex triangles, and every obstacle type
// loaded where the scenario puts it (a body settled on a prism's top rests at the top's height).
#include <gtest/gtest.h>

#include <cmath>

#include "tensegrone/core/error.hpp"
#include "tensegrone/sim/body.hpp"
#include "tensegrone/sim/model_xml.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/roll.hpp"

namespace tensegrone::sim {
namespace {

double area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return 0.5 * a;
}

// An L, clockwise: ear clipping gives n - 2 counter-clockwise triangles covering its area.
TEST(Triangulate, NonConvexPolygonIntoCounterClockwiseTriangles) {
  const std::vector<Vec2> l{{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}};
  const auto tris = triangulate(l);
  ASSERT_EQ(tris.size(), l.size() - 2);
  double sum = 0.0;
  for (const auto& t : tris) {
    const double a = area({l[t[0]], l[t[1]], l[t[2]]});
    EXPECT_GT(a, 0.0);
    sum += a;
  }
  EXPECT_NEAR(sum, std::abs(area(l)), 1e-12);
}

WorldSpec worldWithEveryShape() {
  WorldSpec w;
  w.bounds = Aabb{Vec3(-10, -10, 0), Vec3(10, 10, 6)};
  Obstacle prism;
  prism.type = ShapeType::kPrism;
  prism.polygon = {{0, 0}, {0, 4}, {2, 4}, {2, 2}, {4, 2}, {4, 0}};
  prism.z_min = 0.0;
  prism.z_max = 0.5;
  prism.top_rollable = true;
  Obstacle box;
  box.type = ShapeType::kBox;
  box.center = Vec3(-5, 0, 1);
  box.size = Vec3(2, 1, 2);
  box.yaw_deg = 30;
  Obstacle cyl;
  cyl.type = ShapeType::kCylinder;
  cyl.center = Vec3(-5, 5, 0);
  cyl.radius = 0.5;
  cyl.z_min = 0.0;
  cyl.z_max = 1.0;
  Obstacle sphere;
  sphere.type = ShapeType::kSphere;
  sphere.center = Vec3(5, -5, 2);
  sphere.radius = 0.7;
  w.obstacles = {prism, box, cyl, sphere};
  return w;
}

TEST(Model, BodySettlesOnAPrismTopAtItsHeight) {
  const WorldSpec ws = worldWithEveryShape();
  const world::World world(ws);
  const Tensegrity body(0.8, 45.0);
  const PhysicsSpec p = physicsDefaults(0.8);
  SimBody sim(ws, body, p);
  // On the L's lower arm, well inside its footprint.
  sim.place(body.restingPose(0, 0.5, {0, 4, 8}, Vec2(3.0, 1.0), 0.0));
  const BodyObserver obs(body, world, p.rod_radius_m, kFaceEpsilon * 0.8);
  ASSERT_TRUE(settle(sim, obs, p, 2.0));
  const MeasuredPose m = obs.measure(sim.nodes(), sim.time());
  ASSERT_TRUE(m.face_known);
  EXPECT_EQ(m.face, (FaceNodes{0, 4, 8}));
  const double rigid = 0.5 + body.centreHeight(body.faceIndex({0, 4, 8})) + p.rod_radius_m;
  EXPECT_LT(m.center.z(), rigid);
  EXPECT_GT(m.center.z(), rigid - 0.03 * 0.8);
  EXPECT_TRUE(sim.obstacleContacts().size() >= 1u);  // resting on obstacle 0's top
  for (const RodContact& c : sim.obstacleContacts()) EXPECT_EQ(c.obstacle, 0);
}

TEST(Model, RefusedModelIsAnInputErrorWithMuJoCosMessage) {
  WorldSpec ws;
  ws.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
  PhysicsSpec p = physicsDefaults(0.8);
  p.rod_mass_kg = 0.0;  // MuJoCo refuses massless moving bodies
  p.end_mass_kg = 0.0;
  try {
    SimBody sim(ws, Tensegrity(0.8, 45.0), p);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tensegrone::sim
