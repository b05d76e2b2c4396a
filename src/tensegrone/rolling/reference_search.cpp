#include "tensegrone/rolling/reference_search.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace tensegrone::rolling {
namespace {

struct Node {
  PlanarState state;
  int g = 0;
  int parent = -1;
};

struct Open {
  double f, h;
  int id;
  bool operator>(const Open& o) const { return std::tie(f, h, id) > std::tie(o.f, o.h, o.id); }
};

/// The merging cell of a state, packed in 64 bits (lookup only: no iteration order decides).
std::uint64_t cellKey(const PlanarState& s, double res_m, double res_rad) {
  const auto ix = static_cast<std::int64_t>(std::floor(s.xy.x() / res_m)) & 0xFFFFFF;
  const auto iy = static_cast<std::int64_t>(std::floor(s.xy.y() / res_m)) & 0xFFFFFF;
  const auto ia = static_cast<std::int64_t>(std::floor((s.yaw + kPi) / res_rad)) & 0x3FF;
  return (static_cast<std::uint64_t>(ix) << 40) | (static_cast<std::uint64_t>(iy) << 16) |
         (static_cast<std::uint64_t>(ia) << 5) | static_cast<std::uint64_t>(s.face);
}

}  // namespace

double maxRollTravel(const PrimitiveLibrary& lib, const Tensegrity& t) {
  double best = 0.0;
  for (const Roll& r : t.rolls())
    best = std::max(best, lib.outcome(r.from, r.to).displacement.norm());
  return best;
}

SearchResult referenceSearch(const RollSpace& space, const RollBound& bound,
                             const PlanarState& start, const RollGoal& goal,
                             const SearchOptions& options, const Termination& termination,
                             const SearchGuidance& guidance) {
  SearchResult out;
  const std::vector<int> face_dist = faceDistances(space.tensegrity(), goal.faces);
  const GeodesicField* field = space.library().calibrated() ? nullptr : guidance.field;
  const double travel = maxRollTravel(space.library(), space.tensegrity());
  const bool exact = guidance.weight <= 1.0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Exact: the largest of three lower bounds on the rolls left. Weighted: an estimate.
  auto heuristic = [&](const PlanarState& s) -> double {
    double h = face_dist[s.face];
    if (field != nullptr && !field->reaches(s.xy)) return kInf;
    if (!exact) {
      const GeodesicField* e = guidance.estimate != nullptr && guidance.estimate->reaches(s.xy)
                                   ? guidance.estimate
                                   : field;
      return guidance.weight * std::max(h, e != nullptr ? e->gridDistance(s.xy) / bound.perRoll()
                                                        : bound.rolls(goal.gap(s.xy)));
    }
    h = std::max(h, static_cast<double>(bound.rolls(goal.gap(s.xy))));
    if (field != nullptr) h = std::max(h, std::ceil(field->lowerBound(s.xy) / travel - 1e-9));
    return h;
  };
  const double res_m = options.resolution_m;
  const double res_rad = deg2rad(options.resolution_deg);
  std::vector<Node> nodes{{start, 0, -1}};
  std::unordered_map<std::uint64_t, int> best_g;  // cell -> lowest g reached
  best_g[cellKey(start, res_m, res_rad)] = 0;
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  const double h0 = heuristic(start);
  if (h0 < kInf) open.push({h0, h0, 0});
  while (!open.empty()) {
    if (out.expansions >= options.max_expansions) return out;
    if ((out.expansions & 255) == 0 && termination.expired()) {
      out.stopped_by = termination.reason();
      return out;
    }
    const Open top = open.top();
    open.pop();
    const Node cur = nodes[top.id];
    if (best_g[cellKey(cur.state, res_m, res_rad)] < cur.g) continue;  // reached more cheaply since
    if (goal.reached(cur.state)) {
      for (int i = top.id; i >= 0; i = nodes[i].parent) out.states.push_back(nodes[i].state);
      std::reverse(out.states.begin(), out.states.end());
      out.ok = true;
      out.stopped_by = StopReason::kNone;
      return out;
    }
    ++out.expansions;
    for (const Neighbour& nb : space.tensegrity().neighbours(cur.state.face)) {
      const PlanarState next = space.library().apply(cur.state, nb.face);
      const std::uint64_t key = cellKey(next, res_m, res_rad);
      const auto it = best_g.find(key);
      if (it != best_g.end() && it->second <= cur.g + 1) continue;
      // `next` equals the checked state: a state the field rules out is never checked.
      const double h = heuristic(next);
      if (!(h < kInf)) continue;
      PlanarState checked;
      if (!space.step(cur.state, nb.face, &checked)) continue;
      best_g[key] = cur.g + 1;
      const int id = static_cast<int>(nodes.size());
      nodes.push_back({checked, cur.g + 1, top.id});
      open.push({cur.g + 1 + h, h, id});
    }
  }
  out.exhausted = true;
  return out;
}

}  // namespace tensegrone::rolling
