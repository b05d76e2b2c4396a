// Rolls made by cables: the body's symmetries, and a searched roll landing where the geometry says.
#include <gtest/gtest.h>

#include <algorithm>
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

// The command findGait finds for (0, 4, 10) -> (0, 4, 8) at 45° (docs/sim.md: cable 0, 1-4, at 45
// %).
GaitRoll openToClosed(const Tensegrity& body) {
  GaitRoll g;
  g.from = {0, 4, 10};
  g.to = {0, 4, 8};
  g.cables = {0};
  g.rest_change_m = {-0.45 * body.cableLength()};
  g.timeout_s = 6.0;
  return g;
}

// An open-to-closed roll at 45°: it lands on the face the geometry names, and the measured centre
// travels about the table's 0.3038 L (docs/tensegrity.md).
TEST(GaitSearch, OpenToClosedRollLandsAndTravelsAsTheGeometry) {
  const double L = 0.8;
  const Tensegrity body(L, 45.0);
  const PhysicsSpec p = physicsDefaults(L);
  const GaitRoll g = openToClosed(body);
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
  EXPECT_TRUE(rr.settled);
  EXPECT_EQ(rr.end.face, g.to);
  const double travel = (rr.end.center - before.center).head<2>().norm();
  EXPECT_NEAR(travel, 0.3038 * L, 0.05 * L);
  EXPECT_LT(rr.seconds, 12.0);
}

// The search tries the images of a verified command first: under the body's symmetries the command
// lands on the mapped face for most images (the octocopter on one rod breaks the symmetry a
// little), each found by its first candidate.
TEST(GaitSearch, SymmetricImagesOfAVerifiedCommand) {
  const Tensegrity body(0.8, 45.0);
  const PhysicsSpec p = physicsDefaults(0.8);
  GaitRoll known = openToClosed(body);
  known.verified = true;
  GaitSearchSettings one;
  one.max_candidates_per_roll = 1;  // only the symmetric image
  one.perturbed_samples = 0;        // nominal only: this is about the images
  GaitSearch search(body, p, 7, one);
  int mapped = 0, landed = 0;
  for (const Symmetry& s : bodySymmetries(body)) {
    if (s.face(known.from) == known.from) continue;
    const int r = rollIndex(body, s.face(known.from), s.face(known.to));
    ASSERT_GE(r, 0);
    const GaitRoll g = search.search(r, {known});
    ASSERT_EQ(g.cables.size(), 1u);
    if (g.verified) {
      ++landed;
      EXPECT_EQ(g.cables[0], s.cable(known.cables[0]));
    }
    if (++mapped == 3) break;
  }
  EXPECT_GE(landed, 2);
}

// A closed-to-open roll needs two cables: one of the closed face's contracted alone tips the body
// on past the open face; letting out a cable at the open face's free node keeps it there.
TEST(GaitSearch, ClosedToOpenRollNeedsACableLetOut) {
  const Tensegrity body(0.8, 45.0);
  GaitSearch search(body, physicsDefaults(0.8), 7, {});
  GaitRoll g;
  g.from = {0, 4, 8};
  g.to = {2, 4, 8};
  g.timeout_s = 6.0;
  g.cables = {13};  // 0-4, an edge of the closed face
  g.rest_change_m = {-0.45 * body.cableLength()};
  EXPECT_FALSE(search.verify(g));  // lands on (2, 4, 8), rolls on to (1, 2, 4)
  g.cables = {13, 11};             // and 2-5 let out: 2 is the open face's free node
  g.rest_change_m = {-0.45 * body.cableLength(), 0.2 * body.cableLength()};
  EXPECT_TRUE(search.verify(g));
}

// A roll the candidates cannot make within the budget stays unverified, with the landing face's
// cable as its command.
TEST(GaitSearch, UnfoundRollIsMarkedUnverified) {
  const Tensegrity body(0.8, 45.0);
  GaitSearchSettings two;
  two.max_candidates_per_roll = 2;
  two.max_roll_s = 1.0;  // too short for any contraction to tip the body
  GaitSearch search(body, physicsDefaults(0.8), 7, two);
  const GaitRoll g = search.search(0, {});
  EXPECT_FALSE(g.verified);
  ASSERT_EQ(g.cables.size(), 1u);
  const Edge c = Tensegrity::cables()[g.cables[0]];
  const FaceNodes to = body.faces()[body.rolls()[0].to];
  EXPECT_TRUE(std::count(to.begin(), to.end(), c[0]) && std::count(to.begin(), to.end(), c[1]));
}

}  // namespace
}  // namespace tensegrone::sim
