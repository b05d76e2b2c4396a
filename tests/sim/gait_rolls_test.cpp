// The hard rolls: across a virtual edge (Λ→Λ), and onto an open face at the octocopter's rod pair;
// and the saved state the search starts every candidate from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "tensegrone/sim/calibrate.hpp"
#include "tensegrone/sim/gait.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/roll.hpp"

namespace tensegrone::sim {
namespace {

GaitRoll command(FaceNodes from, FaceNodes to, std::vector<int> cables, std::vector<double> f,
                 const Tensegrity& body) {
  GaitRoll g;
  g.from = from;
  g.to = to;
  g.cables = std::move(cables);
  for (double x : f) g.rest_change_m.push_back(x * body.cableLength());
  g.timeout_s = 6.0;
  return g;
}

// The index in body.rolls() of the roll from `from` to `to` (-1: none).
int rollIndex(const Tensegrity& body, const FaceNodes& from, const FaceNodes& to) {
  for (std::size_t i = 0; i < body.rolls().size(); ++i)
    if (body.faces()[body.rolls()[i].from] == from && body.faces()[body.rolls()[i].to] == to)
      return static_cast<int>(i);
  return -1;
}

// (0, 7, 8) -> (0, 7, 9) over the virtual edge 0-7: the landing face's own cables (0-9, 7-9)
// contracted together only pull node 9 toward the edge; the rod above node 8 (4-5) swung over the
// edge — 0-4, 5-7, 2-4, 2-5 contracted by 60 %, 4-8, 5-8 let out — carries the centre across.
TEST(GaitRolls, OpenToOpenRollSwingsTheRodAboveOverTheVirtualEdge) {
  const Tensegrity body(0.8, 45.0);
  GaitSearch search(body, physicsDefaults(0.8), 7, {});
  EXPECT_FALSE(search.verify(command({0, 7, 8}, {0, 7, 9}, {8, 17}, {-0.45, -0.45}, body)));
  EXPECT_TRUE(search.verify(command({0, 7, 8}, {0, 7, 9}, {13, 22, 18, 11, 1, 23},
                                    {-0.6, -0.6, -0.6, -0.6, 0.2, 0.2}, body)));
}

// (0, 9, 10) -> (0, 4, 10): node 4 carries the octocopter's rod end, and with one cable at node 4
// let out the body rolls on over 0-4 to (0, 4, 8); with two (1-4 and 2-4) it stays.
TEST(GaitRolls, ClosedToOpenRollAtTheOctocopterRodLetsTwoCablesOut) {
  const Tensegrity body(0.8, 45.0);
  GaitSearch search(body, physicsDefaults(0.8), 7, {});
  EXPECT_FALSE(search.verify(command({0, 9, 10}, {0, 4, 10}, {8, 0}, {-0.45, 0.2}, body)));
  EXPECT_TRUE(search.verify(command({0, 9, 10}, {0, 4, 10}, {8, 0, 18}, {-0.45, 0.2, 0.2}, body)));
}

// (7, 9, 11) -> (3, 9, 11) lands nominally with cable 3 (1-5) contracted by 45 % or by 55 % and
// cable 15 (5-11) let out; in the search's perturbed worlds (docs/sim.md, Gait search) the 55 %
// command lands more often, so the search keeps it. The counts match calibrate's own execution of
// the same worlds (sampleRoll: a fresh model settled on the face, no early stop).
TEST(GaitRolls, PerturbedWorldsPreferTheCommandWithAMargin) {
  const Tensegrity body(0.8, 45.0);
  const PhysicsSpec p = physicsDefaults(0.8);
  GaitSearchSettings settings;
  settings.perturbed_samples = 4;  // as the search
  settings.steep_world = false;    // the drawn worlds only: sampleRoll's oracle places at yaw 0
  GaitSearch search(body, p, 1, settings);
  const int roll = rollIndex(body, {7, 9, 11}, {3, 9, 11});
  ASSERT_GE(roll, 0);
  const Scenario sc;  // L = 0.8 m, 45°
  const PerturbSpec perturb = parsePerturb("default");
  const auto oracle = [&](const GaitRoll& g) {
    int landed = 0;
    for (int j = 0; j < settings.perturbed_samples; ++j)
      landed += sampleRoll(sc, g, gaitSearchWorld(p, perturb, 1, roll, j)).landed;
    return landed;
  };
  GaitRoll tight = command({7, 9, 11}, {3, 9, 11}, {3, 15}, {-0.45, 0.2}, body);
  GaitRoll margin = command({7, 9, 11}, {3, 9, 11}, {3, 15}, {-0.55, 0.2}, body);
  tight.speed_m_per_s = margin.speed_m_per_s = p.motor_speed_m_per_s;
  ASSERT_TRUE(search.verify(tight));
  ASSERT_TRUE(search.verify(margin));
  const int t = search.perturbedLandings(roll, tight), m = search.perturbedLandings(roll, margin);
  EXPECT_LT(t, m);
  EXPECT_EQ(t, oracle(tight));
  EXPECT_EQ(m, oracle(margin));
  // Counting stops once the command cannot beat the best: one world failed, all are needed.
  if (t < settings.perturbed_samples) {
    EXPECT_LT(search.perturbedLandings(roll, tight, settings.perturbed_samples - 1),
              settings.perturbed_samples);
  }
}

// The steep worlds: the drawn world after the last, with the ground at the top of the tilt range.
TEST(GaitRolls, SteepWorldsAreDrawnWorldsAtTheTopOfTheTiltRange) {
  const PhysicsSpec p = physicsDefaults(0.8);
  const PerturbSpec perturb = parsePerturb("default");
  const RunSettings drawn = gaitSearchWorld(p, perturb, 1, 40, 4);
  const std::optional<RunSettings> steep = gaitSearchSteepWorld(p, perturb, 1, 40, 4);
  ASSERT_TRUE(steep);
  EXPECT_EQ(steep->ground_tilt_deg, 2.0);  // default: ground_tilt_deg=0:2
  EXPECT_LT(drawn.ground_tilt_deg, 2.0);
  EXPECT_EQ(steep->physics.friction, drawn.physics.friction);
  EXPECT_EQ(steep->actuator_delay_s, drawn.actuator_delay_s);
  EXPECT_FALSE(gaitSearchSteepWorld(p, parsePerturb("friction=0.7:1.3"), 1, 40, 4));
  GaitSearchSettings s;
  EXPECT_EQ(gaitSearchWorlds(s), 4 + kSteepWorlds);
  s.perturb = "friction=0.7:1.3";  // no tilt: no steep worlds
  EXPECT_EQ(gaitSearchWorlds(s), 4);
  s.perturb = "default";
  s.steep_world = false;
  EXPECT_EQ(gaitSearchWorlds(s), 4);
  s.steep_world = true;
  s.perturbed_samples = 0;  // nominal only
  EXPECT_EQ(gaitSearchWorlds(s), 0);
}

// (3, 6, 11) -> (3, 9, 11), cable 21 (6-11) contracted and cable 7 (9-10) let out: by 45 % it
// lands in the 4 drawn worlds but not on the steepest ground falling some way from the face (it
// missed 16 of 100 of calibrate's worlds, all with a tilt above 1.3°); by 55 % it lands in all 8.
TEST(GaitRolls, SteepWorldsPreferTheCommandThatTipsOnTheSteepestGround) {
  const Tensegrity body(0.8, 45.0);
  const PhysicsSpec p = physicsDefaults(0.8);
  GaitSearch search(body, p, 1, {});
  const int roll = rollIndex(body, {3, 6, 11}, {3, 9, 11});
  ASSERT_GE(roll, 0);
  GaitRoll tight = command({3, 6, 11}, {3, 9, 11}, {21, 7}, {-0.45, 0.2}, body);
  GaitRoll margin = command({3, 6, 11}, {3, 9, 11}, {21, 7}, {-0.55, 0.2}, body);
  tight.speed_m_per_s = margin.speed_m_per_s = p.motor_speed_m_per_s;
  const int all = gaitSearchWorlds({});
  EXPECT_LT(search.perturbedLandings(roll, tight), all);
  EXPECT_EQ(search.perturbedLandings(roll, margin), all);
}

// calibrate arrives on an open face from a closed one when the table has one: a body placed on a
// closed face rests as after a roll onto it, on an open face not always.
TEST(Calibrate, ArrivesFromAClosedFaceFirst) {
  const auto roll = [](FaceNodes from, FaceNodes to, bool verified = true) {
    GaitRoll g;
    g.from = from;
    g.to = to;
    g.verified = verified;
    return g;
  };
  GaitTable t;
  t.rolls = {roll({2, 4, 8}, {2, 5, 8}), roll({1, 2, 6}, {2, 5, 6}, false),
             roll({2, 5, 6}, {2, 5, 8}), roll({5, 7, 8}, {2, 5, 8})};
  const GaitRoll to578 = roll({2, 5, 8}, {5, 7, 8}), to256 = roll({2, 5, 8}, {2, 5, 6});
  EXPECT_EQ(arrivalFor(t, to578), &t.rolls[2]);  // (2, 5, 6): closed, not the roll's own `to`
  EXPECT_EQ(arrivalFor(t, to256), &t.rolls[3]);  // (5, 7, 8)
  // Onto (2, 5, 6) there is only an unverified roll: none.
  EXPECT_EQ(arrivalFor(t, roll({2, 5, 6}, {2, 5, 8})), nullptr);
  t.rolls.resize(1);  // only the open face's roll onto (2, 5, 8)
  EXPECT_EQ(arrivalFor(t, to578), &t.rolls[0]);
}

// Restoring a saved state continues exactly as the run it was saved from.
TEST(GaitRolls, RestoredStateRepeatsTheRunBitForBit) {
  const double L = 0.8;
  const Tensegrity body(L, 45.0);
  const PhysicsSpec p = physicsDefaults(L);
  WorldSpec flat;
  flat.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
  SimBody sim(flat, body, p);
  sim.place(body.restingPose(kGround, 0.0, {0, 4, 8}, Vec2::Zero(), 0.0));
  for (int i = 0; i < 100; ++i) sim.step();
  RestLengths r = sim.nominalRestLengths();
  r[13] -= 0.1;
  sim.commandRestLengths(r);  // pending and moving rest lengths are part of the state
  const auto saved = sim.save();
  const Nodes before = sim.nodes();
  const auto run = [&] {
    for (int i = 0; i < 300; ++i) sim.step();
    return sim.nodes();
  };
  const Nodes first = run();
  const double t = sim.time();
  sim.restore(*saved);
  const Nodes again = run();
  EXPECT_EQ(sim.time(), t);
  for (int n = 0; n < Tensegrity::kNodes; ++n) EXPECT_EQ(first[n], again[n]) << "node " << n;
  double moved = 0.0;
  for (int n = 0; n < Tensegrity::kNodes; ++n)
    moved = std::max(moved, (first[n] - before[n]).norm());
  EXPECT_GT(moved, 1e-4);  // the cable's contraction moved the body: the runs compared are not rest
}

// A roll started still does not depend on the roll that brought the body to its face: (0, 7, 9)
// -> (7, 9, 11) after arriving from the closed face (0, 9, 10) and after arriving over the virtual
// edge from (0, 7, 8). Ended "at rest" only (the settle rule), the two outcomes differed by 1.8
// degrees and 6 mm: the body was still creeping on its soft-friction contacts (docs/sim.md,
// Rolling). Still, they differ by 0.04 degrees and 0.13 mm (0.12 degrees with a still speed of
// 1/30 of the settle speed instead of 1/100).
TEST(GaitRolls, ARollStartedStillDoesNotDependOnTheRollBefore) {
  const Tensegrity body(0.8, 45.0);
  const Scenario sc;  // L = 0.8 m, 45°
  RunSettings nominal;
  nominal.physics = physicsDefaults(0.8);
  const GaitRoll from_closed = command({0, 9, 10}, {0, 7, 9}, {7, 2}, {-0.45, 0.2}, body);
  const GaitRoll from_open = command({0, 7, 8}, {0, 7, 9}, {22, 23, 11, 13, 18, 1},
                                     {-0.6, 0.2, -0.6, -0.6, -0.6, 0.2}, body);
  const GaitRoll roll = command({0, 7, 9}, {7, 9, 11}, {2}, {-0.45}, body);
  const RollSample a = sampleRoll(sc, roll, nominal, &from_closed);
  const RollSample b = sampleRoll(sc, roll, nominal, &from_open);
  ASSERT_TRUE(a.arrived && a.landed) << a.reason;
  ASSERT_TRUE(b.arrived && b.landed) << b.reason;
  EXPECT_LT((a.displacement - b.displacement).norm(), 0.0005);
  EXPECT_LT(std::abs(a.yaw_change_deg - b.yaw_change_deg), 0.1);
}

}  // namespace
}  // namespace tensegrone::sim
