#include "tensegrone/roadmap/mode_graph.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

#include "tensegrone/roadmap/uvd.hpp"

namespace tensegrone::roadmap {
namespace {

bool isEnd(int node) { return node == 0 || node == 1; }

/// One direction of an edge: to node `to` through edge `edge` at energy `cost` (unweighted).
struct Step {
  int to = 0;
  int edge = 0;
  double cost = 0.0;
};
using Adjacency = std::vector<std::vector<Step>>;

Adjacency adjacency(const Roadmap& roadmap, GraphKind graph) {
  Adjacency adj(roadmap.nodes.size());
  for (std::size_t i = 0; i < roadmap.edges.size(); ++i) {
    const RoadmapEdge& e = roadmap.edges[i];
    if (!inGraph(roadmap, e, graph)) continue;
    const int id = static_cast<int>(i);
    adj[e.a].push_back({e.b, id, e.cost});
    adj[e.b].push_back({e.a, id, e.reverse_cost});
  }
  return adj;
}

Polyline orientedPolyline(const RoadmapEdge& e, int from) {
  if (from == e.a) return e.polyline;
  return Polyline(e.polyline.rbegin(), e.polyline.rend());
}

Polyline wholePolyline(const GuidePath& path) {
  Polyline all;
  for (const GuideLeg& leg : path.legs) {
    for (const Vec3& p : leg.polyline) {
      if (all.empty() || (all.back() - p).norm() > 1e-12) all.push_back(p);
    }
  }
  return all;
}

bool sameLegTypes(const GuidePath& p1, const GuidePath& p2) {
  if (p1.legs.size() != p2.legs.size()) return false;
  for (std::size_t i = 0; i < p1.legs.size(); ++i) {
    if (p1.legs[i].mode != p2.legs[i].mode || p1.legs[i].surface != p2.legs[i].surface) {
      return false;
    }
  }
  return true;
}

}  // namespace

const char* toString(GraphKind g) {
  switch (g) {
    case GraphKind::kAir:
      return "air";
    case GraphKind::kGround:
      return "ground";
    case GraphKind::kJoint:
      return "joint";
  }
  return "joint";
}

bool inGraph(const Roadmap& roadmap, const RoadmapEdge& edge, GraphKind graph) {
  if (graph == GraphKind::kJoint) return true;
  if (graph == GraphKind::kGround) return edge.mode == Mode::kRoll;
  if (edge.mode != Mode::kFly) return false;
  const bool a_air = roadmap.nodes[edge.a].label == kAir;
  const bool b_air = roadmap.nodes[edge.b].label == kAir;
  return (a_air || isEnd(edge.a)) && (b_air || isEnd(edge.b));
}

namespace {

// Dijkstra (Sec. 3: "we use the Dijkstra algorithm to search for paths from the starting point to
// the destination point on graphs containing only aerial nodes, only terrestrial nodes, and ...").
// The graph's adjacency is built once by the caller (distinctGuidePaths reweights it per search).
std::optional<Route> cheapestRouteOn(const Roadmap& roadmap, const Adjacency& adj,
                                     const std::vector<double>& weight) {
  if (roadmap.nodes.size() < 2) return std::nullopt;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(roadmap.nodes.size(), inf);
  std::vector<int> via(roadmap.nodes.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  dist[0] = 0.0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (u == 1) break;
    for (const Step& s : adj[u]) {
      const double cost = s.cost * weight[s.edge];
      if (d + cost < dist[s.to]) {
        dist[s.to] = d + cost;
        via[s.to] = s.edge;
        open.push({dist[s.to], s.to});
      }
    }
  }
  if (dist[1] == inf) return std::nullopt;
  Route route;
  for (int n = 1; n != 0;) {
    const RoadmapEdge& e = roadmap.edges[via[n]];
    route.nodes.push_back(n);
    route.edges.push_back(via[n]);
    n = e.a == n ? e.b : e.a;
  }
  route.nodes.push_back(0);
  std::reverse(route.nodes.begin(), route.nodes.end());
  std::reverse(route.edges.begin(), route.edges.end());
  return route;
}

}  // namespace

std::optional<Route> cheapestRoute(const Roadmap& roadmap, GraphKind graph,
                                   const std::vector<double>& weight) {
  return cheapestRouteOn(roadmap, adjacency(roadmap, graph), weight);
}

GuidePath toGuidePath(const Roadmap& roadmap, const Route& route, GraphKind graph) {
  GuidePath path;
  path.graph = toString(graph);
  path.nodes = route.nodes;
  for (std::size_t i = 0; i < route.edges.size(); ++i) {
    const int from = route.nodes[i];
    const RoadmapEdge& e = roadmap.edges[route.edges[i]];
    const double cost = from == e.a ? e.cost : e.reverse_cost;
    const SurfaceId surface = e.mode == Mode::kRoll ? roadmap.nodes[from].label : kAir;
    if (path.legs.empty() || path.legs.back().mode != e.mode ||
        path.legs.back().surface != surface) {
      path.legs.push_back({e.mode, surface, {roadmap.nodes[from].position}, 0.0, {}});
    }
    GuideLeg& leg = path.legs.back();
    const Polyline poly = orientedPolyline(e, from);
    leg.polyline.insert(leg.polyline.end(), poly.begin() + 1, poly.end());
    leg.cost += cost;
    path.cost += cost;
  }
  return path;
}

bool sameClass(const GuidePath& p1, const GuidePath& p2, const CheckLine& line_free,
               double delta_t) {
  if (!sameLegTypes(p1, p2)) return false;
  return uvdDeformableByLines(wholePolyline(p1), wholePolyline(p2), line_free, delta_t);
}

std::vector<GuidePath> distinctGuidePaths(const Roadmap& roadmap, GraphKind graph, int k,
                                          const CheckLine& line_free, double delta_t) {
  std::vector<GuidePath> kept;
  std::vector<double> weight(roadmap.edges.size(), 1.0);
  const Adjacency adj = adjacency(roadmap, graph);
  for (int search = 0; search < 4 * k + 4 && static_cast<int>(kept.size()) < k; ++search) {
    const auto route = cheapestRouteOn(roadmap, adj, weight);
    if (!route) break;
    for (int e : route->edges) weight[e] *= 2.0;
    GuidePath path = toGuidePath(roadmap, *route, graph);
    const bool known = std::any_of(kept.begin(), kept.end(), [&](const GuidePath& other) {
      return other.nodes == path.nodes || sameClass(other, path, line_free, delta_t);
    });
    if (!known) kept.push_back(std::move(path));
  }
  std::stable_sort(kept.begin(), kept.end(),
                   [](const GuidePath& x, const GuidePath& y) { return x.cost < y.cost; });
  return kept;
}

}  // namespace tensegrone::roadmap
