#pragma once
// Rolling peer: a regular-hexagon lattice A* (the body as a regular icosahedron with the same face
// graph rolling on a triangle lattice; rolling_peers.cpp describes the model), its roll sequence
// executed in the exact model.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

#include "peer_runs.hpp"

namespace tensegrone::bench {

using Cell = std::array<int, 2>;  ///< lattice coordinates (i, j): o + a (i u + j v)

/// A lattice state: the face down and the lattice vertices its three nodes sit on (in the order
/// of Tensegrity::faces()[face]).
struct LatticeState {
  int face = 0;
  std::array<Cell, 3> v{};
  std::array<int, 7> key() const {
    return {face, v[0][0], v[0][1], v[1][0], v[1][1], v[2][0], v[2][1]};
  }
  /// Three times the footprint's centroid in lattice coordinates: one key per cell.
  Cell cell() const { return {v[0][0] + v[1][0] + v[2][0], v[0][1] + v[1][1] + v[2][1]}; }
};

/// The triangle lattice with edge a = sqrt(3) * step, so that neighbouring footprint centroids
/// (the honeycomb of centre positions) are `step` apart. Unit vectors u and v = u turned by +60°;
/// the start footprint's nodes, in counter-clockwise order seen from above, sit on (0,0), (1,0),
/// (0,1), with u along its first edge and the centroid at the start's centre.
class HexLattice {
 public:
  HexLattice(const Tensegrity& t, const Pose& start, double step)
      : t_(t), a_(std::sqrt(3.0) * step) {
    const PlanarState s = planarState(t, start);
    const std::array<Vec3, Tensegrity::kNodes> nodes = t.worldNodes(start);
    const FaceNodes& f = t.faces()[s.face];
    std::array<Vec2, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = nodes[f[k]].head<2>();
    const Vec2 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const bool ccw = e1.x() * e2.y() - e1.y() * e2.x() > 0;
    const std::array<int, 3> order =
        ccw ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 1};
    start_.face = s.face;
    const std::array<Cell, 3> at{Cell{0, 0}, Cell{1, 0}, Cell{0, 1}};
    for (int k = 0; k < 3; ++k) start_.v[order[k]] = at[k];
    u_ = (p[order[1]] - p[order[0]]).normalized();
    v_ = Vec2(0.5 * u_.x() - std::sqrt(0.75) * u_.y(), std::sqrt(0.75) * u_.x() + 0.5 * u_.y());
    o_ = s.xy - a_ * (u_ + v_) / 3.0;
  }

  const LatticeState& start() const { return start_; }
  double edge() const { return a_; }
  Vec2 point(double i, double j) const { return o_ + a_ * (i * u_ + j * v_); }
  /// Lattice coordinates of a world point (the inverse of point()).
  Vec2 coords(const Vec2& xy) const {
    Eigen::Matrix2d m;
    m.col(0) = a_ * u_;
    m.col(1) = a_ * v_;
    return m.inverse() * (xy - o_);
  }
  Vec2 centroid(const LatticeState& s) const {
    const Cell c = s.cell();
    return point(c[0] / 3.0, c[1] / 3.0);
  }
  /// The roll over the edge opposite slot k: the new face is the neighbour across that edge, its
  /// third node lands on the opposite node's mirror image, P + Q - R.
  LatticeState roll(const LatticeState& s, int k) const {
    const Neighbour& nb = t_.neighbours(s.face)[k];
    const FaceNodes& from = t_.faces()[s.face];
    const FaceNodes& to = t_.faces()[nb.face];
    const Cell& r = s.v[k];
    const Cell& p = s.v[(k + 1) % 3];
    const Cell& q = s.v[(k + 2) % 3];
    LatticeState n;
    n.face = nb.face;
    for (int m = 0; m < 3; ++m) {
      const int node = to[m];
      if (node == from[(k + 1) % 3]) {
        n.v[m] = p;
      } else if (node == from[(k + 2) % 3]) {
        n.v[m] = q;
      } else {
        n.v[m] = {p[0] + q[0] - r[0], p[1] + q[1] - r[1]};
      }
    }
    return n;
  }

 private:
  const Tensegrity& t_;
  double a_;
  LatticeState start_;
  Vec2 u_, v_, o_;
};

/// The conservative clearance test: the bounding sphere, centred at the resting centre height
/// above a cell's centroid (and above the midpoint of a move), keeps clearance + 1 cm from every
/// obstacle and stays inside the bounds. Verdicts are memoized per point (lookup only).
class LatticeClearance {
 public:
  LatticeClearance(const world::World& w, const Tensegrity& t, const HexLattice& lattice,
                   double height, double clearance)
      : w_(w),
        lattice_(lattice),
        radius_(t.boundingRadius()),
        height_(height),
        need_(t.boundingRadius() + clearance + 0.01) {}

  /// Cells are given by LatticeState::cell() (three times the centroid's lattice coordinates).
  bool cellFree(const Cell& c) const { return pointFree({2 * c[0], 2 * c[1]}); }
  bool moveFree(const Cell& a, const Cell& b) const {
    return cellFree(b) && pointFree({a[0] + b[0], a[1] + b[1]});
  }

 private:
  /// A point given as six times its lattice coordinates.
  bool pointFree(const Cell& six) const {
    const auto it = memo_.find(six);
    if (it != memo_.end()) return it->second;
    const Vec2 xy = lattice_.point(six[0] / 6.0, six[1] / 6.0);
    const Aabb& b = w_.bounds();
    bool ok = xy.x() - radius_ >= b.min.x() && xy.y() - radius_ >= b.min.y() &&
              xy.x() + radius_ <= b.max.x() && xy.y() + radius_ <= b.max.y();
    ok = ok && w_.signedDistanceUpTo(Vec3(xy.x(), xy.y(), height_), need_) >= need_;
    memo_.emplace(six, ok);
    return ok;
  }

  const world::World& w_;
  const HexLattice& lattice_;
  double radius_, height_, need_;
  mutable std::map<Cell, bool> memo_;
};

/// The three cells across a cell's edges. An upward triangle (i,j), (i+1,j), (i,j+1) has the key
/// (3i+1, 3j+1); a downward one (3i+2, 3j+2); mirroring a vertex over the opposite edge moves the
/// key by these offsets.
inline std::array<Cell, 3> cellNeighbours(const Cell& c) {
  const bool up = ((c[0] % 3) + 3) % 3 == 1;
  const int sign = up ? 1 : -1;
  return {Cell{c[0] + sign, c[1] + sign}, Cell{c[0] + sign, c[1] - 2 * sign},
          Cell{c[0] - 2 * sign, c[1] + sign}};
}

/// Rolls from each cell to the nearest goal cell (centroid within the tolerance) on the free
/// lattice, by breadth-first search from the goal cells, run until the start's label plus `extra`
/// layers; an unlabelled cell is at least one layer beyond. Ignores faces, so it is a lower bound
/// on the rolls left for every lattice state on that cell (the A*'s heuristic).
class CellDistance {
 public:
  CellDistance(const HexLattice& lattice, const LatticeClearance& clear,
               const rolling::RollGoal& goal, const Cell& start, int extra,
               const Termination& termination) {
    std::vector<Cell> layer = goalCells(lattice, clear, goal);
    for (const Cell& c : layer) label_.emplace(c, 0);
    for (depth_ = 0; !layer.empty(); ++depth_) {
      const auto s = label_.find(start);
      if (s != label_.end() && depth_ >= s->second + extra) break;
      if (termination.expired()) break;
      std::vector<Cell> next;
      for (const Cell& c : layer)
        for (const Cell& n : cellNeighbours(c))
          if (label_.count(n) == 0 && clear.moveFree(c, n)) {
            label_.emplace(n, depth_ + 1);
            next.push_back(n);
          }
      layer.swap(next);
    }
    exhausted_ = layer.empty();
  }
  /// False when the search ran out of cells before reaching the start: the goal is enclosed.
  bool reaches(const Cell& c) const { return label_.count(c) > 0 || !exhausted_; }
  int at(const Cell& c) const {
    const auto it = label_.find(c);
    return it != label_.end() ? it->second : depth_ + 1;
  }

 private:
  static std::vector<Cell> goalCells(const HexLattice& lattice, const LatticeClearance& clear,
                                     const rolling::RollGoal& goal) {
    const Vec2 g = lattice.coords(goal.xy);
    const int r = static_cast<int>(std::ceil(goal.tolerance / lattice.edge())) + 2;
    std::vector<Cell> cells;
    for (int i = static_cast<int>(std::floor(g.x())) - r; i <= g.x() + r; ++i)
      for (int j = static_cast<int>(std::floor(g.y())) - r; j <= g.y() + r; ++j)
        for (const Cell& c : {Cell{3 * i + 1, 3 * j + 1}, Cell{3 * i + 2, 3 * j + 2}})
          if ((lattice.point(c[0] / 3.0, c[1] / 3.0) - goal.xy).norm() <= goal.tolerance &&
              clear.cellFree(c))
            cells.push_back(c);
    return cells;
  }

  std::map<Cell, int> label_;
  int depth_ = 0;
  bool exhausted_ = false;
};

struct LatticePlan {
  bool ok = false;
  std::vector<int> faces;     ///< faces rolled onto, in order
  std::vector<Vec2> centres;  ///< where the lattice puts the centre after each roll
};

struct LatticeNode {
  LatticeState state;
  int g = 0;
  int parent = -1;
};

/// A* over lattice states, one roll per edge, heuristic max(cell distance, face-graph distance to a
/// goal face): both are lower bounds on the rolls left.
inline LatticePlan latticeAStar(const HexLattice& lattice, const LatticeClearance& clear,
                                const rolling::RollGoal& goal,
                                const std::vector<int>& face_distance,
                                const Termination& termination) {
  LatticePlan plan;
  const Cell start = lattice.start().cell();
  if (!clear.cellFree(start)) return plan;
  const CellDistance cells(lattice, clear, goal, start, 12, termination);
  if (!cells.reaches(start)) return plan;
  std::vector<LatticeNode> nodes{{lattice.start(), 0, -1}};
  const auto h = [&](const LatticeState& s) {
    return std::max(cells.at(s.cell()), face_distance[s.face]);
  };
  using Entry = std::tuple<int, int, int>;  // f, -g (deeper first), node index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::map<std::array<int, 7>, int> best_g{{lattice.start().key(), 0}};
  open.push({h(lattice.start()), 0, 0});
  for (long expansions = 0; !open.empty(); ++expansions) {
    if (expansions % 256 == 0 && termination.expired()) return plan;
    const int index = std::get<2>(open.top());
    open.pop();
    const LatticeNode node = nodes[index];
    if (best_g[node.state.key()] < node.g) continue;
    if (goal.reached({lattice.centroid(node.state), 0.0, node.state.face})) {
      plan.ok = true;
      for (int i = index; nodes[i].parent >= 0; i = nodes[i].parent) {
        plan.faces.push_back(nodes[i].state.face);
        plan.centres.push_back(lattice.centroid(nodes[i].state));
      }
      std::reverse(plan.faces.begin(), plan.faces.end());
      std::reverse(plan.centres.begin(), plan.centres.end());
      return plan;
    }
    for (int k = 0; k < 3; ++k) {
      const LatticeState next = lattice.roll(node.state, k);
      if (!clear.moveFree(node.state.cell(), next.cell())) continue;
      const auto [it, fresh] = best_g.emplace(next.key(), node.g + 1);
      if (!fresh && it->second <= node.g + 1) continue;
      it->second = node.g + 1;
      nodes.push_back({next, node.g + 1, index});
      open.push({node.g + 1 + h(next), -(node.g + 1), static_cast<int>(nodes.size()) - 1});
    }
  }
  return plan;
}

/// Plans on the lattice, then executes its face sequence in the exact model.
inline Run runLattice(const LegContext& c, double step) {
  Run run;
  const Stopwatch watch;
  const HexLattice lattice(c.t, c.leg.start, step);
  const LatticeClearance clear(c.world, c.t, lattice,
                               c.t.centreHeight(c.t.faceIndex(c.leg.start.face)), c.spec.clearance);
  const LatticePlan plan =
      latticeAStar(lattice, clear, c.goal, rolling::faceDistances(c.t, c.goal.faces),
                   Termination::afterSeconds(c.time_limit_s));
  watch.stop(&run);
  if (plan.ok) execute(c, "lattice", plan.faces, plan.centres, &run);
  return run;
}

/// The mean centre travel over the 60 directed rolls (docs/tensegrity.md's table: 48 Δ↔Λ rolls and
/// 12 Λ↔Λ rolls).
inline double meanRollTravel(const Tensegrity& t) {
  double sum = 0.0;
  for (const Roll& r : t.rolls()) sum += r.travel;
  return sum / static_cast<double>(t.rolls().size());
}

}  // namespace tensegrone::bench
