#pragma once
// The roadmap seen as three mode graphs (paper Sec. 3, Fig. 9 d-f) and the guide-path search on
// them.
#include <functional>
#include <optional>
#include <vector>

#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/roadmap/uvd.hpp"
#include "tensegrone/roadmap/visibility.hpp"

namespace tensegrone::roadmap {

/// kAir: air-air links, plus takeoff and landing links at the start or goal only.
/// kGround: roll links only (terrestrial-only). kJoint: every link.
enum class GraphKind { kAir, kGround, kJoint };
const char* toString(GraphKind g);  ///< "air", "ground", "joint"

bool inGraph(const Roadmap& roadmap, const RoadmapEdge& edge, GraphKind graph);

/// A route through the roadmap: nodes from start (0) to goal (1), and the edge taken before each
/// node after the first.
struct Route {
  std::vector<int> nodes;
  std::vector<int> edges;
};

/// Dijkstra from node 0 to node 1 over `graph`'s edges, each direction costing its energy times
/// weight[edge] (one weight per edge of roadmap.edges). Ties go to the lower node number.
std::optional<Route> cheapestRoute(const Roadmap& roadmap, GraphKind graph,
                                   const std::vector<double>& weight);

/// The route as legs: consecutive links of one mode (and, rolling, one surface) form a leg; a fly
/// leg runs from its takeoff node through air nodes to its landing node or the hover goal.
GuidePath toGuidePath(const Roadmap& roadmap, const Route& route, GraphKind graph);

/// Two guide paths are one class when their legs have the same modes and surfaces in order and
/// their whole polylines pass the UVD test (Alg. 4) with each check line decided by `line_free`.
bool sameClass(const GuidePath& p1, const GuidePath& p2, const CheckLine& line_free,
               double delta_t);

/// Up to k cheapest topologically distinct guide paths of `graph`, cheapest first: Dijkstra is
/// rerun with the edges of each path found weighted up (x2 per use), and a path is kept only when
/// it is in no kept path's class. At most 4k + 4 searches.
std::vector<GuidePath> distinctGuidePaths(const Roadmap& roadmap, GraphKind graph, int k,
                                          const CheckLine& line_free, double delta_t);

}  // namespace tensegrone::roadmap
