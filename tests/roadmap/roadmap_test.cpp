#include "tensegrone/roadmap/roadmap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>

#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/roadmap/query.hpp"
#include "tensegrone/roadmap/visibility.hpp"
#include "tensegrone/roadmap/visibility_roadmap.hpp"
#include "worlds.hpp"

namespace tensegrone::roadmap {
namespace {

using testing::box;
using testing::makeQuery;
using testing::makeWorld;

Roadmap build(const world::World& world, const RoadmapQuery& query, std::uint64_t seed = 1) {
  Rng rng(seed);
  return buildRoadmap(world, query, RoadmapSettings{}, rng, Termination{});
}

std::vector<const GuidePath*> pathsOf(const Roadmap& r, const std::string& graph) {
  std::vector<const GuidePath*> out;
  for (const GuidePath& p : r.guide_paths) {
    if (p.graph == graph) out.push_back(&p);
  }
  return out;
}

// Independent oracle: is there a walk from node 0 to node 1 using only edges `use` accepts, that
// takes at least one edge `must` accepts (breadth-first over (node, taken) states)?
template <class Use, class Must>
bool walkExists(const Roadmap& r, Use use, Must must) {
  std::vector<std::array<bool, 2>> seen(r.nodes.size(), {false, false});
  std::vector<std::pair<int, int>> frontier{{0, 0}};
  seen[0][0] = true;
  while (!frontier.empty()) {
    const auto [n, taken] = frontier.back();
    frontier.pop_back();
    if (n == 1 && taken) return true;
    for (const RoadmapEdge& e : r.edges) {
      if ((e.a != n && e.b != n) || !use(e)) continue;
      const int m = e.a == n ? e.b : e.a;
      const int t = taken || must(e) ? 1 : 0;
      if (!seen[m][t]) {
        seen[m][t] = true;
        frontier.push_back({m, t});
      }
    }
  }
  return false;
}

// Independent oracle: Bellman-Ford over every edge, both directions with their own costs.
double cheapestByBellmanFord(const Roadmap& r) {
  std::vector<double> d(r.nodes.size(), std::numeric_limits<double>::infinity());
  d[0] = 0.0;
  for (std::size_t round = 0; round < r.nodes.size(); ++round) {
    for (const RoadmapEdge& e : r.edges) {
      d[e.b] = std::min(d[e.b], d[e.a] + e.cost);
      d[e.a] = std::min(d[e.a], d[e.b] + e.reverse_cost);
    }
  }
  return d[1];
}

// The paper's Fig. 9 in miniature (top view, 30 x 20 x 6 m): start S and goal G on the ground, a
// box with a rollable top T (8 x 8, 2 m high) between them, open ground around it.
//
//   y=20 +------------------------------+
//        |          +--------+          |
//        |  S       |   T    |       G  |   S (3, 10), G (27, 10)
//        |          +--------+          |
//   y=0  +------------------------------+
class Fig9Like : public ::testing::Test {
 protected:
  world::World world = makeWorld(Vec3(30, 20, 6), {box(15, 10, 8, 8, 2.0, true)});
  RoadmapQuery query = makeQuery(Vec2(3, 10), Vec2(27, 10));
  Roadmap roadmap = build(world, query);
  const world::World& w() const { return world; }
  SurfaceId labelOf(int n) const { return roadmap.nodes[n].label; }
};

TEST_F(Fig9Like, JointGraphHoldsRollingRollFlyRollAndTopRollingPaths) {
  const auto is_roll = [](const RoadmapEdge& e) { return e.mode == Mode::kRoll; };
  const auto any = [](const RoadmapEdge&) { return true; };
  // 1-10-2: rolling only.
  EXPECT_TRUE(walkExists(roadmap, is_roll, any));
  // 1-3-7-2: roll, fly, roll without touching the top.
  const auto off_top = [&](const RoadmapEdge& e) { return labelOf(e.a) != 0 && labelOf(e.b) != 0; };
  EXPECT_TRUE(
      walkExists(roadmap, off_top, [](const RoadmapEdge& e) { return e.mode == Mode::kFly; }));
  // 1-3-8-5-4-2: rolls on the obstacle's top on the way.
  EXPECT_TRUE(walkExists(roadmap, any, [&](const RoadmapEdge& e) {
    return e.mode == Mode::kRoll && labelOf(e.a) == 0;
  }));
}

TEST_F(Fig9Like, EachGraphGivesGuidePathsOfItsModes) {
  const auto joint = pathsOf(roadmap, "joint");
  const auto ground = pathsOf(roadmap, "ground");
  const auto air = pathsOf(roadmap, "air");
  ASSERT_FALSE(joint.empty());
  ASSERT_FALSE(ground.empty());
  ASSERT_FALSE(air.empty());
  // Around the box above and below: two ground classes at least.
  EXPECT_GE(ground.size(), 2u);
  for (const GuidePath* p : ground) {
    for (const GuideLeg& leg : p->legs) EXPECT_EQ(leg.mode, Mode::kRoll);
  }
  for (const GuidePath* p : air) {
    ASSERT_EQ(p->legs.size(), 1u);
    EXPECT_EQ(p->legs[0].mode, Mode::kFly);
  }
  // Rolling is the cheapest here (1/m against 3/m and 15 per flight): the joint graph's best path
  // is the optimum of every edge, found independently.
  EXPECT_NEAR(joint.front()->cost, cheapestByBellmanFord(roadmap), 1e-9);
  EXPECT_LE(joint.front()->cost, ground.front()->cost + 1e-9);
  EXPECT_TRUE(
      std::is_sorted(roadmap.guide_paths.begin(), roadmap.guide_paths.end(),
                     [](const GuidePath& a, const GuidePath& b) { return a.cost < b.cost; }));
}

// Legs meet at the switch points; costs follow the energy model leg by leg; a fly leg starts at its
// takeoff node resting on a surface and ends at its landing node.
TEST_F(Fig9Like, GuidePathLegsAreConsistent) {
  const EnergyModel& e = query.energy;
  for (const GuidePath& p : roadmap.guide_paths) {
    ASSERT_FALSE(p.legs.empty());
    EXPECT_TRUE(p.legs.front().polyline.front().isApprox(query.start));
    EXPECT_TRUE(p.legs.back().polyline.back().isApprox(query.goal));
    double total = 0.0;
    for (std::size_t i = 0; i < p.legs.size(); ++i) {
      const GuideLeg& leg = p.legs[i];
      if (i > 0) {
        EXPECT_TRUE(leg.polyline.front().isApprox(p.legs[i - 1].polyline.back()));
        EXPECT_NE(leg.mode, p.legs[i - 1].mode);
      }
      double expected = 0.0;
      if (leg.mode == Mode::kRoll) {
        const double z = (leg.surface == kGround ? 0.0 : 2.0) + query.centre_height;
        for (const Vec3& q : leg.polyline) EXPECT_NEAR(q.z(), z, 1e-12);
        expected = e.roll_per_m * polylineLength(leg.polyline);
      } else {
        const SurfaceId from =
            w().surfaceAt(leg.polyline.front() - Vec3(0, 0, query.centre_height));
        const SurfaceId to = w().surfaceAt(leg.polyline.back() - Vec3(0, 0, query.centre_height));
        EXPECT_NE(from, kAir);  // takes off from a resting node
        EXPECT_NE(to, kAir);    // lands on one (the goal is on the ground here)
        double rise = 0.0;
        for (std::size_t j = 1; j < leg.polyline.size(); ++j) {
          rise += std::max(0.0, leg.polyline[j].z() - leg.polyline[j - 1].z());
        }
        // The climb leaves vertically.
        EXPECT_NEAR(leg.polyline[1].x(), leg.polyline[0].x(), 1e-12);
        expected = e.fly_per_m * polylineLength(leg.polyline) + e.climb_per_m * rise + e.takeoff +
                   e.landing;
      }
      EXPECT_NEAR(leg.cost, expected, 1e-9);
      total += leg.cost;
    }
    EXPECT_NEAR(p.cost, total, 1e-9);
  }
}

TEST_F(Fig9Like, SameSeedSameRoadmap) {
  const Roadmap again = build(world, query);
  ASSERT_EQ(again.nodes.size(), roadmap.nodes.size());
  ASSERT_EQ(again.edges.size(), roadmap.edges.size());
  for (std::size_t i = 0; i < again.nodes.size(); ++i) {
    EXPECT_EQ(again.nodes[i].position, roadmap.nodes[i].position);
    EXPECT_EQ(again.nodes[i].label, roadmap.nodes[i].label);
    EXPECT_EQ(again.nodes[i].kind, roadmap.nodes[i].kind);
  }
  for (std::size_t i = 0; i < again.edges.size(); ++i) {
    EXPECT_EQ(again.edges[i].a, roadmap.edges[i].a);
    EXPECT_EQ(again.edges[i].b, roadmap.edges[i].b);
    EXPECT_EQ(again.edges[i].cost, roadmap.edges[i].cost);
  }
  ASSERT_EQ(again.guide_paths.size(), roadmap.guide_paths.size());
  for (std::size_t i = 0; i < again.guide_paths.size(); ++i) {
    EXPECT_EQ(again.guide_paths[i].nodes, roadmap.guide_paths[i].nodes);
  }
  const Roadmap other = build(world, query, 2);
  EXPECT_NE(other.nodes[2].position, roadmap.nodes[2].position);
}

TEST_F(Fig9Like, GuardsOfOneSpaceDoNotSeeEachOther) {
  // Alg. 2: a sample that sees a guard of its own space never becomes a guard.
  const ModeVisibility vis(world, query);
  const double delta = RoadmapSettings{}.visibility_radius;
  for (std::size_t i = 0; i < roadmap.nodes.size(); ++i) {
    for (std::size_t j = i + 1; j < roadmap.nodes.size(); ++j) {
      const RoadmapNode& a = roadmap.nodes[i];
      const RoadmapNode& b = roadmap.nodes[j];
      if (a.kind != NodeKind::kGuard || b.kind != NodeKind::kGuard || a.label != b.label) continue;
      if (i < 2 || (a.position - b.position).norm() > delta) continue;  // start, goal are given
      EXPECT_FALSE(vis.link(b.position, b.label, a.position, a.label)) << i << " " << j;
    }
  }
}

// scenarios/paper_fig9.yaml; body figures from docs/tensegrity.md, L = 0.8: centre height 0.4241 L
// on a closed face (the default robot's) and bounding radius 0.559 L (the equal-tension shape's,
// a little above the default's 0.552 L).
TEST(PaperFig9Scenario, JointGraphHoldsTheThreeKindsOfPath) {
  const Scenario sc =
      io::readScenarioFile(std::string(TENSEGRONE_SOURCE_DIR) + "/scenarios/paper_fig9.yaml");
  const world::World world(sc.world);
  const BodyFigures body{0.559 * 0.8, 0.3, 0.4241 * 0.8, 0.4241 * 0.8};
  const RoadmapQuery query = queryOf(sc, world, body);
  Rng rng(sc.planner.seed);
  const Roadmap r = buildRoadmap(world, query, sc.planner.roadmap, rng, Termination{});
  const auto any = [](const RoadmapEdge&) { return true; };
  const auto label = [&](int n) { return r.nodes[n].label; };
  EXPECT_TRUE(walkExists(
      r, [](const RoadmapEdge& e) { return e.mode == Mode::kRoll; }, any));
  const auto ground_or_air = [&](const RoadmapEdge& e) {
    return (label(e.a) == kGround || label(e.a) == kAir) &&
           (label(e.b) == kGround || label(e.b) == kAir);
  };
  EXPECT_TRUE(
      walkExists(r, ground_or_air, [](const RoadmapEdge& e) { return e.mode == Mode::kFly; }));
  EXPECT_TRUE(walkExists(
      r, any, [&](const RoadmapEdge& e) { return e.mode == Mode::kRoll && label(e.a) == 0; }));
}

// Side view of a plateau (20 x 20 x 8 m): a tall box P (6 x 6 x 4) with a rollable top holding the
// goal G; the start S on the ground.
//
//   z=8 +--------------------+
//       |          G         |
//       |       +-----+      |
//       |  S    |  P  |      |
//   z=0 +-------+-----+------+
TEST(Plateau, TopIsReachedOnlyThroughTheAir) {
  const world::World world = makeWorld(Vec3(20, 20, 8), {box(14, 14, 6, 6, 4.0, true)});
  RoadmapQuery query = makeQuery(Vec2(3, 3), Vec2(14, 14));
  query.goal.z() = 4.0 + query.centre_height;
  query.goal_surface = 0;
  const Roadmap r = build(world, query);
  EXPECT_TRUE(pathsOf(r, "ground").empty());
  const auto joint = pathsOf(r, "joint");
  ASSERT_FALSE(joint.empty());
  for (const GuidePath* p : joint) {
    const bool flies = std::any_of(p->legs.begin(), p->legs.end(),
                                   [](const GuideLeg& l) { return l.mode == Mode::kFly; });
    EXPECT_TRUE(flies);
    EXPECT_EQ(world.surfaceAt(p->legs.back().polyline.back() - Vec3(0, 0, query.centre_height)), 0);
  }
  EXPECT_FALSE(pathsOf(r, "air").empty());
}

// Top view: a wall W across the whole map (1 m thick, 5 m high, top not rollable).
//
//   y=20 +-------+-+-------+
//        |  S    |W|    G  |
//   y=0  +-------+-+-------+
class Wall : public ::testing::Test {
 protected:
  world::World world = makeWorld(Vec3(30, 20, 8), {box(15, 10, 1, 20, 5.0, false)});
  RoadmapQuery query = makeQuery(Vec2(3, 10), Vec2(27, 10));
};

TEST_F(Wall, NoTerrestrialPathButAJointOne) {
  const Roadmap r = build(world, query);
  EXPECT_TRUE(pathsOf(r, "ground").empty());
  const auto joint = pathsOf(r, "joint");
  ASSERT_FALSE(joint.empty());
  bool over = false;
  for (const GuideLeg& leg : joint.front()->legs) {
    for (const Vec3& p : leg.polyline) over |= leg.mode == Mode::kFly && p.z() > 5.0;
  }
  EXPECT_TRUE(over);
}

TEST_F(Wall, ARollingOnlyRobotHasNoGuidePath) {
  query.can_fly = false;
  const Roadmap r = build(world, query);
  EXPECT_TRUE(r.guide_paths.empty());
  for (const RoadmapNode& n : r.nodes) EXPECT_NE(n.label, kAir);
}

TEST_F(Wall, AFlyingOnlyRobotUsesTheAirGraph) {
  query.can_roll = false;
  query.goal = Vec3(27, 10, 4);
  query.goal_surface = kAir;  // a hover goal
  const Roadmap r = build(world, query);
  ASSERT_FALSE(r.guide_paths.empty());
  for (const GuidePath& p : r.guide_paths) {
    EXPECT_EQ(p.graph, "air");
    ASSERT_EQ(p.legs.size(), 1u);
    EXPECT_EQ(p.legs[0].mode, Mode::kFly);
    EXPECT_TRUE(p.legs[0].polyline.back().isApprox(query.goal));
  }
}

TEST_F(Wall, ABudgetOfZeroSamplesStopsAtOnceAndAnExpiredDeadlineSaysSo) {
  RoadmapSettings s;
  s.max_samples = 0;
  Rng rng(1);
  const Roadmap none = buildRoadmap(world, query, s, rng, Termination{});
  EXPECT_EQ(none.samples, 0);
  EXPECT_EQ(none.nodes.size(), 2u);
  EXPECT_EQ(none.stopped_by, StopReason::kBudget);
  const auto now = [] { return Termination::Clock::time_point{}; };
  const Termination expired(Termination::Clock::time_point{}, now);
  const Roadmap cut = buildRoadmap(world, query, RoadmapSettings{}, rng, expired);
  EXPECT_EQ(cut.samples, 0);
  EXPECT_EQ(cut.stopped_by, StopReason::kDeadline);
}

// The budget: samples_per_m3 per cubic metre of the bounds, between min_samples and max_samples.
TEST(SampleBudget, GrowsWithTheBoundsVolumeBetweenTheFloorAndTheCap) {
  RoadmapSettings s;
  const auto boxOf = [](double x, double y, double z) { return Aabb{Vec3::Zero(), Vec3(x, y, z)}; };
  EXPECT_EQ(sampleBudget(s, boxOf(40, 40, 8)), 1536);  // ceil(0.12 * 12800)
  EXPECT_EQ(sampleBudget(s, boxOf(10, 10, 5)), s.min_samples);
  EXPECT_EQ(sampleBudget(s, boxOf(1000, 1000, 100)), s.max_samples);
  s.max_samples = 0;
  EXPECT_EQ(sampleBudget(s, boxOf(40, 40, 8)), 0);
}

// The stopping rule ends sampling before the budget once start and goal are connected and M draws
// made no progress (after min_samples draws); without it the whole budget is drawn.
TEST_F(Wall, TheStallRuleStopsEarlyWithAConnectedRoadmap) {
  RoadmapSettings s;
  s.min_samples = 200;  // the budget here: ceil(0.12 * 4800) = 576 draws
  RoadmapQuery flying = query;
  flying.can_roll = false;  // connected through the air: nothing more to wait for
  Rng rng(3);
  const Roadmap stalled = buildRoadmap(world, flying, s, rng, Termination{});
  EXPECT_EQ(stalled.stopped_by, StopReason::kStall);
  EXPECT_GE(stalled.samples, s.min_samples);
  EXPECT_LT(stalled.samples, sampleBudget(s, world.bounds()));
  EXPECT_FALSE(pathsOf(stalled, "air").empty());
  s.stall_draws = 0;
  Rng again(3);
  const Roadmap full = buildRoadmap(world, flying, s, again, Termination{});
  EXPECT_EQ(full.stopped_by, StopReason::kBudget);
  EXPECT_EQ(full.samples, sampleBudget(s, world.bounds()));
  EXPECT_GE(full.nodes.size(), stalled.nodes.size());  // the air was already covered
}

// A rolling robot keeps sampling 4x longer while the terrestrial graph does not join start and
// goal (here: never, the wall has no gap), though the joint graph joined them through the air.
TEST_F(Wall, TheStallRuleWaitsForTheTerrestrialGraphOfARollingRobot) {
  RoadmapSettings s;
  s.min_samples = 0;
  s.stall_draws = 30;
  s.samples_per_m3 = 1.0;  // a budget of 4800 draws: the rule, not the budget, stops it
  Rng rng(3);
  const Roadmap r = buildRoadmap(world, query, s, rng, Termination{});
  EXPECT_EQ(r.stopped_by, StopReason::kStall);
  EXPECT_GE(r.samples, 4 * s.stall_draws);
  EXPECT_FALSE(pathsOf(r, "joint").empty());
  EXPECT_TRUE(pathsOf(r, "ground").empty());
}

// The stopping rule waits for the terrestrial graph only where it can join start and goal: a
// rolling robot resting on one surface at both (roll links never leave a surface).
TEST(StallRule, WaitsForATerrestrialJoinOnlyOnOneSurface) {
  // Two touching tops at 4 m (obstacles 0 and 1: one surface) and a lone one (obstacle 2).
  const world::World world = makeWorld(
      Vec3(30, 20, 8),
      {box(5, 5, 4, 4, 4.0, true), box(9, 5, 4, 4, 4.0, true), box(20, 10, 4, 4, 4.0, true)});
  RoadmapQuery q = makeQuery(Vec2(3, 15), Vec2(27, 15));
  EXPECT_TRUE(waitsForTerrestrialJoin(world, q));  // ground to ground
  q.goal_surface = 2;
  EXPECT_FALSE(waitsForTerrestrialJoin(world, q));  // ground to a top
  q.start_surface = 0;
  q.goal_surface = 1;
  EXPECT_TRUE(waitsForTerrestrialJoin(world, q));  // one surface named by two of its tops
  q.goal_surface = 2;
  EXPECT_FALSE(waitsForTerrestrialJoin(world, q));  // two tops
  q.goal_surface = kAir;
  EXPECT_FALSE(waitsForTerrestrialJoin(world, q));  // a hover goal
  q.goal_surface = 0;
  q.can_roll = false;
  EXPECT_FALSE(waitsForTerrestrialJoin(world, q));  // a robot that only flies
}

}  // namespace
}  // namespace tensegrone::roadmap
