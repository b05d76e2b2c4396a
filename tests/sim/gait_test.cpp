// Rolls made by cables: the body's symmetries, and a searched roll landing where the geometry says.
#include <gtest/gtest.h>

#include <set>

#include "tensegrone/sim/gait.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/roll.hpp"
#include "tensegrone/sim/symmetry.hpp"

namespace tensegrone::sim {
namespace {

TEST(Symmetry, PermutationsKeepRodsCablesAndFaces) {
  const Tensegrity body(0.8, 45.0);
  const auto syms = bodySymmetries(body);
  ASSERT_GE(syms.size(), 12u);  // at least the rotations of the tetrahedral group
  std::set<std::array<int, 12>> distinct;
  for (const Symmetry& s : syms) {
    distinct.insert(s.node);
    for (const Edge& r : Tensegrity::rods()) {
      const int a = s.node[r[0]], b = s.node[r[1]];
      bool rod = false;
      for (const Edge& q : Tensegrity::rods())
        rod |= (q[0] == a && q[1] == b) || (q[0] == b && q[1] == a);
      EXPECT_TRUE(rod);
    }
    for (const FaceNodes& f : body.faces()) {
      EXPECT_GE(body.faceIndex(s.face(f)), 0);
      EXPECT_EQ(body.isClosed(body.faceIndex(s.face(f))), body.isClosed(body.faceIndex(f)));
    }
  }
  EXPECT_EQ(distinct.size(), syms.size());
}

int rollIndex(const Tensegrity& body, FaceNodes from, FaceNodes to) {
  for (std::size_t i = 0; i < body.rolls().size(); ++i)
    if (body.faces()[body.rolls()[i].from] == from && body.faces()[body.rolls()[i].to] == to)
      return static_cast<int>(i);
  return -1;
}

// An open-to-closed roll at 45°: found, it lands on the face the geometry names, and the measured
// centre travels about the table's 0.3038 L (docs/tensegrity.md), its image under a symmetry too.
TEST(GaitSearch, OpenToClosedRollLandsAndTravelsAsTheGeometry) {
  const double L = 0.8;
  const Tensegrity body(L, 45.0);
  const PhysicsSpec p = physicsDefaults(L);
  GaitSearchSettings settings;
  settings.max_candidates_per_roll = 12;
  GaitSearch search(body, p, 7, settings);
  const int r = rollIndex(body, {0, 4, 10}, {0, 4, 8});
  ASSERT_GE(r, 0);
  const GaitRoll g = search.search(r, {});
  ASSERT_TRUE(g.verified);
  ASSERT_FALSE(g.cables.empty());
  EXPECT_LT(g.rest_change_m[0], 0.0);

  // Run it again, measured: travel of the centre's projection.
  WorldSpec flat;
  flat.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
  const world::World world(flat);
  SimBody sim(flat, body, p);
  const BodyObserver obs(body, world, p.rod_radius_m, kFaceEpsilon * L);
  sim.place(body.restingPose(kGround, 0.0, g.from, Vec2::Zero(), 0.0));
  ASSERT_TRUE(settle(sim, obs, p, 3.0));
  const MeasuredPose before = obs.measure(sim.nodes(), sim.time());
  const RollResult rr = executeRoll(sim, obs, p, g);
  EXPECT_TRUE(rr.landed);
  EXPECT_EQ(rr.end.face, g.to);
  const double travel = (rr.end.center - before.center).head<2>().norm();
  EXPECT_NEAR(travel, 0.3038 * L, 0.05 * L);

  // The same command mapped by the body's symmetries lands on the mapped face, for most images
  // (the octocopter on one rod breaks the symmetry a little).
  std::vector<GaitRoll> known{g};
  int mapped = 0, landed = 0;
  for (const Symmetry& s : bodySymmetries(body)) {
    if (s.face(g.from) == g.from) continue;
    const int r2 = rollIndex(body, s.face(g.from), s.face(g.to));
    ASSERT_GE(r2, 0);
    GaitSearchSettings one;
    one.max_candidates_per_roll = 1;  // only the symmetric image
    GaitSearch again(body, p, 7, one);
    const GaitRoll g2 = again.search(r2, known);
    landed += g2.verified ? 1 : 0;
    if (++mapped == 4) break;
  }
  EXPECT_EQ(mapped, 4);
  EXPECT_GE(landed, 2);
}

}  // namespace
}  // namespace tensegrone::sim
