// The mode graphs and their guide-path search against brute force on small random roadmaps: the
// cheapest route is the cheapest of all simple paths in the graph (enumerated), legs group the
// route's links by mode and surface, and the distinct guide paths are pairwise of other classes.
#include "tensegrone/roadmap/mode_graph.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "tensegrone/core/random.hpp"

namespace tensegrone::roadmap {
namespace {

/// Nodes 0 (start, on the ground) and 1 (goal), then ground, surface-3 and air nodes; random links
/// of the modes their ends allow, asymmetric energies, polylines straight from a to b.
Roadmap randomRoadmap(Rng& rng, int n) {
  Roadmap r;
  for (int i = 0; i < n; ++i) {
    RoadmapNode node;
    const int kind = i < 2 ? 0 : static_cast<int>(rng.uniformInt(3));
    node.label = kind == 0 ? kGround : kind == 1 ? SurfaceId{3} : kAir;
    node.position = Vec3(rng.uniform(0, 10), rng.uniform(0, 10), node.label == kAir ? 2.0 : 0.0);
    r.nodes.push_back(node);
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (rng.uniform01() > 0.45) continue;
      RoadmapEdge e;
      e.a = a;
      e.b = b;
      const bool same_surface = r.nodes[a].label == r.nodes[b].label && r.nodes[a].label != kAir;
      e.mode = same_surface && rng.uniform01() < 0.7 ? Mode::kRoll : Mode::kFly;
      e.cost = rng.uniform(1, 10);
      e.reverse_cost = e.cost * rng.uniform(0.5, 2.0);
      e.polyline = {r.nodes[a].position, r.nodes[b].position};
      r.edges.push_back(e);
    }
  return r;
}

/// The cheapest simple path from 0 to 1 over `graph`'s edges (depth-first over all of them).
double bruteCheapest(const Roadmap& r, GraphKind graph, const std::vector<double>& weight) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<bool> on(r.nodes.size(), false);
  std::function<void(int, double)> dfs = [&](int u, double cost) {
    if (cost >= best) return;
    if (u == 1) {
      best = cost;
      return;
    }
    on[u] = true;
    for (std::size_t i = 0; i < r.edges.size(); ++i) {
      const RoadmapEdge& e = r.edges[i];
      if (!inGraph(r, e, graph) || (e.a != u && e.b != u)) continue;
      const int v = e.a == u ? e.b : e.a;
      if (!on[v]) dfs(v, cost + (e.a == u ? e.cost : e.reverse_cost) * weight[i]);
    }
    on[u] = false;
  };
  dfs(0, 0.0);
  return best;
}

TEST(ModeGraph, WhichLinksEachGraphHolds) {
  Roadmap r;
  r.nodes = {{Vec3(0, 0, 0), kGround, NodeKind::kGuard},
             {Vec3(9, 0, 0), kGround, NodeKind::kGuard},
             {Vec3(3, 0, 0), kGround, NodeKind::kGuard},
             {Vec3(5, 0, 2), kAir, NodeKind::kGuard}};
  const RoadmapEdge roll{0, 2, 1, 1, Mode::kRoll, {}};
  const RoadmapEdge takeoff_at_start{0, 3, 1, 1, Mode::kFly, {}};
  const RoadmapEdge takeoff_elsewhere{2, 3, 1, 1, Mode::kFly, {}};
  const RoadmapEdge air_to_goal{3, 1, 1, 1, Mode::kFly, {}};
  for (const RoadmapEdge& e : {roll, takeoff_at_start, takeoff_elsewhere, air_to_goal})
    EXPECT_TRUE(inGraph(r, e, GraphKind::kJoint));
  EXPECT_TRUE(inGraph(r, roll, GraphKind::kGround));
  EXPECT_FALSE(inGraph(r, takeoff_at_start, GraphKind::kGround));
  EXPECT_FALSE(inGraph(r, roll, GraphKind::kAir));
  EXPECT_TRUE(inGraph(r, takeoff_at_start, GraphKind::kAir));
  EXPECT_FALSE(inGraph(r, takeoff_elsewhere, GraphKind::kAir));  // only at the start or goal
  EXPECT_TRUE(inGraph(r, air_to_goal, GraphKind::kAir));
  EXPECT_STREQ(toString(GraphKind::kAir), "air");
}

TEST(ModeGraph, CheapestRouteIsTheCheapestSimplePath) {
  Rng rng(21);
  int routes = 0, none = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Roadmap r = randomRoadmap(rng, 7);
    std::vector<double> weight(r.edges.size());
    for (double& w : weight) w = rng.uniform(0.5, 3.0);
    for (const GraphKind g : {GraphKind::kAir, GraphKind::kGround, GraphKind::kJoint}) {
      const double brute = bruteCheapest(r, g, weight);
      const std::optional<Route> route = cheapestRoute(r, g, weight);
      if (brute == std::numeric_limits<double>::infinity()) {
        EXPECT_FALSE(route.has_value());
        ++none;
        continue;
      }
      ASSERT_TRUE(route.has_value());
      ++routes;
      ASSERT_EQ(route->nodes.size(), route->edges.size() + 1);
      EXPECT_EQ(route->nodes.front(), 0);
      EXPECT_EQ(route->nodes.back(), 1);
      double cost = 0.0;
      for (std::size_t i = 0; i < route->edges.size(); ++i) {
        const RoadmapEdge& e = r.edges[route->edges[i]];
        EXPECT_TRUE(inGraph(r, e, g));
        const int from = route->nodes[i], to = route->nodes[i + 1];
        ASSERT_TRUE((e.a == from && e.b == to) || (e.b == from && e.a == to));
        cost += (e.a == from ? e.cost : e.reverse_cost) * weight[route->edges[i]];
      }
      EXPECT_NEAR(cost, brute, 1e-9);

      // As legs: one per run of links of one mode and surface, costs unweighted, polylines joined.
      const GuidePath p = toGuidePath(r, *route, g);
      EXPECT_EQ(p.graph, toString(g));
      EXPECT_EQ(p.nodes, route->nodes);
      double unweighted = 0.0, legs = 0.0;
      int runs = 0;
      Mode prev_mode = Mode::kRoll;
      SurfaceId prev_surface = kAir;
      for (std::size_t i = 0; i < route->edges.size(); ++i) {
        const RoadmapEdge& e = r.edges[route->edges[i]];
        const SurfaceId s = e.mode == Mode::kRoll ? r.nodes[route->nodes[i]].label : kAir;
        runs += i == 0 || e.mode != prev_mode || s != prev_surface;
        prev_mode = e.mode;
        prev_surface = s;
        unweighted += e.a == route->nodes[i] ? e.cost : e.reverse_cost;
      }
      ASSERT_EQ(static_cast<int>(p.legs.size()), runs);
      for (const GuideLeg& leg : p.legs) legs += leg.cost;
      EXPECT_NEAR(p.cost, unweighted, 1e-9);
      EXPECT_NEAR(legs, unweighted, 1e-9);
      EXPECT_EQ(p.legs.front().polyline.front(), r.nodes[0].position);
      EXPECT_EQ(p.legs.back().polyline.back(), r.nodes[1].position);
      for (std::size_t k = 1; k < p.legs.size(); ++k)
        EXPECT_EQ(p.legs[k].polyline.front(), p.legs[k - 1].polyline.back());
    }
  }
  EXPECT_GT(routes, 100);
  EXPECT_GT(none, 10);
}

TEST(ModeGraph, DistinctGuidePathsArePairwiseOfOtherClasses) {
  Rng rng(5);
  const CheckLine all_free = [](const Vec3&, const Vec3&) { return true; };
  const CheckLine all_blocked = [](const Vec3&, const Vec3&) { return false; };
  int tested = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Roadmap r = randomRoadmap(rng, 8);
    const std::vector<double> ones(r.edges.size(), 1.0);
    const std::optional<Route> best = cheapestRoute(r, GraphKind::kJoint, ones);
    const std::vector<GuidePath> blocked =
        distinctGuidePaths(r, GraphKind::kJoint, 4, all_blocked, 0.1);
    if (!best) {
      EXPECT_TRUE(blocked.empty());
      continue;
    }
    ++tested;
    ASSERT_FALSE(blocked.empty());
    EXPECT_LE(blocked.size(), 4u);
    // The first search is the plain cheapest route, and nothing is cheaper than it.
    EXPECT_NEAR(blocked.front().cost, toGuidePath(r, *best, GraphKind::kJoint).cost, 1e-9);
    for (std::size_t i = 0; i < blocked.size(); ++i) {
      if (i > 0) {
        EXPECT_LE(blocked[i - 1].cost, blocked[i].cost);
      }
      for (std::size_t j = 0; j < i; ++j) EXPECT_NE(blocked[i].nodes, blocked[j].nodes);
    }
    // Every line free: paths with the same legs' modes and surfaces are one class, so at most one
    // path per such signature is kept.
    const std::vector<GuidePath> merged =
        distinctGuidePaths(r, GraphKind::kJoint, 4, all_free, 0.1);
    ASSERT_FALSE(merged.empty());
    for (std::size_t i = 0; i < merged.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_FALSE(sameClass(merged[i], merged[j], all_free, 0.1)) << trial;
    EXPECT_LE(merged.size(), blocked.size());
  }
  EXPECT_GT(tested, 30);
}

}  // namespace
}  // namespace tensegrone::roadmap
