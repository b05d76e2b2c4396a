#pragma once
// The literature's second simplification of rolling (docs/benchmarks.md "## Rolling peers"; the
// paper's Sec. 1 on its refs. [14]-[16]): a restricted-transition unfolded-icosahedron Dijkstra.
// The hull's faces are unfolded onto the ground plane as the body rolls (a face's footprint turns
// about the shared edge onto the plane; the new footprint is the new face's *true* triangle from
// Tensegrity, not a regular lattice), only the rolls Δ→Λ and Λ→Δ are allowed (no Λ→Λ over a virtual
// edge: the "certain adjacent faces cannot be transformed" condition of those methods; on a closed
// start it leaves the Δ→Λ→Δ steps of the prototype's fast gait), states are merged on an x-y grid
// per face (the first footprint to reach a cell keeps it), every roll is tested by a conservative
// bounding-ball sweep, and the goal is a footprint whose centre is within the tolerance on a goal
// face. Costs are rolls, so Dijkstra expands in breadth-first order. With only these rolls the
// unfolding is discrete (60 orientations; two footprints on one face >= 0.5 m apart,
// unfolded_peer.hpp's self-check), so merging on cells under 0.35 m only joins coinciding
// footprints: no drift. Used by unfolded_peer.hpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <vector>

#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/roll_space.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::bench {

/// The contact footprint: the face on the ground and its three nodes' ground positions, in the
/// order of Tensegrity::faces()[face] (ascending node numbers).
struct Footprint {
  int face = -1;
  std::array<Vec2, 3> v{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
};

/// The footprint of a resting pose: its contact face's nodes projected on the ground.
inline Footprint footprintOf(const Tensegrity& t, const Pose& pose) {
  Footprint f;
  f.face = t.faceIndex(pose.face);
  const std::array<Vec3, Tensegrity::kNodes> w = t.worldNodes(pose);
  for (int m = 0; m < 3; ++m) f.v[m] = w[t.faces()[f.face][m]].head<2>();
  return f;
}

/// The footprint's circumcentre: the centre's projection (all nodes lie on one sphere).
inline Vec2 circumcentre(const Footprint& f) {
  const Vec2 b = f.v[1] - f.v[0], c = f.v[2] - f.v[0];
  const double d = 2.0 * (b.x() * c.y() - b.y() * c.x());
  const double b2 = b.squaredNorm(), c2 = c.squaredNorm();
  return f.v[0] + Vec2(c.y() * b2 - b.y() * c2, b.x() * c2 - c.x() * b2) / d;
}

/// The planar state of a footprint: yaw = direction from the centre to the face's lowest-numbered
/// node (docs/scenario.md), which is v[0].
inline PlanarState planarOf(const Footprint& f) {
  const Vec2 c = circumcentre(f);
  const Vec2 d = f.v[0] - c;
  return {c, std::atan2(d.y(), d.x()), f.face};
}

inline double nodeDistance(const Tensegrity& t, int a, int b) {
  return (t.nodesBody()[a] - t.nodesBody()[b]).norm();
}

/// Unfolding over the edge opposite slot k: P and Q stay, the new face's third node X lands on the
/// far side of PQ from the old third node R, at its true distances |XP| and |XQ|.
inline Footprint unfold(const Tensegrity& t, const Footprint& f, int k) {
  const FaceNodes& from = t.faces()[f.face];
  const Neighbour& nb = t.neighbours(f.face)[k];
  const int p = from[(k + 1) % 3], q = from[(k + 2) % 3];
  const Vec2 &vp = f.v[(k + 1) % 3], &vq = f.v[(k + 2) % 3], &vr = f.v[k];
  const Vec2 e = vq - vp;
  const double len = e.norm();
  const Vec2 along = e / len;
  Vec2 across(-along.y(), along.x());
  if (across.dot(vr - vp) > 0) across = -across;
  Footprint n;
  n.face = nb.face;
  const FaceNodes& to = t.faces()[nb.face];
  for (int m = 0; m < 3; ++m) {
    if (to[m] == p) {
      n.v[m] = vp;
    } else if (to[m] == q) {
      n.v[m] = vq;
    } else {
      const double xp = nodeDistance(t, to[m], p), xq = nodeDistance(t, to[m], q);
      const double a = (xp * xp - xq * xq + len * len) / (2.0 * len);
      n.v[m] = vp + a * along + std::sqrt(std::max(0.0, xp * xp - a * a)) * across;
    }
  }
  return n;
}

/// The restricted transition set: every roll except Λ→Λ (over a virtual edge).
inline bool transitionAllowed(const Tensegrity& t, int from, int to) {
  return t.isClosed(from) || t.isClosed(to);
}

/// Conservative collision test of one unfolded roll: the body stays inside its bounding ball about
/// the centre, and the centre turns about the shared edge on an arc from above one circumcentre to
/// above the other. The arc is covered by two chords (through its midpoint), each chord's ball
/// sweep tested with World::segmentClear at radius + clearance + the chord's sag + 1 cm, and the
/// three points' balls must lie inside the bounds.
class UnfoldedClearance {
 public:
  UnfoldedClearance(const world::World& w, const Tensegrity& t, double clearance)
      : w_(w), t_(t), radius_(t.boundingRadius()), clearance_(clearance) {}

  bool rollFree(const Footprint& from, int k, const Footprint& to) const {
    const Vec2 p = from.v[(k + 1) % 3], q = from.v[(k + 2) % 3];
    const Vec2 along = (q - p).normalized();
    const Vec2 c0 = circumcentre(from), c1 = circumcentre(to);
    const Vec2 foot = p + along.dot(c0 - p) * along;
    const double z = w_.groundHeight();
    const Vec3 u0((c0 - foot).x(), (c0 - foot).y(), t_.centreHeight(from.face));
    const Vec3 u1((c1 - foot).x(), (c1 - foot).y(), t_.centreHeight(to.face));
    const double d = u0.norm();
    const Vec3 mid = d * (u0 + u1).normalized();
    const double half_angle = std::acos(std::clamp(u0.dot(mid) / (d * d), -1.0, 1.0));
    const double sag = d * (1.0 - std::cos(0.5 * half_angle));
    const Vec3 base(foot.x(), foot.y(), z);
    const Vec3 a = base + u0, m = base + mid, b = base + u1;
    const double need = radius_ + clearance_ + sag + 0.01;
    return inBounds(a) && inBounds(m) && inBounds(b) && w_.segmentClear(a, m, need) &&
           w_.segmentClear(m, b, need);
  }

 private:
  bool inBounds(const Vec3& c) const {
    const Aabb& box = w_.bounds();
    return c.x() - radius_ >= box.min.x() && c.y() - radius_ >= box.min.y() &&
           c.x() + radius_ <= box.max.x() && c.y() + radius_ <= box.max.y() &&
           c.z() + radius_ <= box.max.z();
  }

  const world::World& w_;
  const Tensegrity& t_;
  double radius_, clearance_;
};

/// States merged per face on square cells of `cell_m` over the world's bounds (a dense table).
class FootprintCells {
 public:
  FootprintCells(const Aabb& bounds, double cell_m)
      : min_(bounds.min.head<2>()),
        cell_(cell_m),
        nx_(static_cast<int>(std::ceil((bounds.max.x() - bounds.min.x()) / cell_m)) + 1),
        ny_(static_cast<int>(std::ceil((bounds.max.y() - bounds.min.y()) / cell_m)) + 1),
        taken_(static_cast<std::size_t>(nx_) * ny_ * Tensegrity::kFaces, false) {}

  /// Claims the cell of a footprint's centre on its face; false when it was taken already (or lies
  /// outside the bounds).
  bool claim(const Footprint& f) {
    const Vec2 c = (circumcentre(f) - min_) / cell_;
    const int ix = static_cast<int>(std::floor(c.x())), iy = static_cast<int>(std::floor(c.y()));
    if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return false;
    const std::size_t i = (static_cast<std::size_t>(iy) * nx_ + ix) * Tensegrity::kFaces + f.face;
    if (taken_[i]) return false;
    taken_[i] = true;
    return true;
  }

 private:
  Vec2 min_;
  double cell_;
  int nx_, ny_;
  std::vector<bool> taken_;
};

struct UnfoldedPlan {
  bool ok = false;
  bool exhausted = false;     ///< every reachable merged state was expanded without a goal
  std::vector<int> faces;     ///< faces rolled onto, in order
  std::vector<Vec2> centres;  ///< the unfolding's centre after each roll
  long expansions = 0;
};

struct UnfoldedNode {
  Footprint footprint;
  int rolls = 0;
  int parent = -1;
};

inline UnfoldedPlan tracePlan(const std::vector<UnfoldedNode>& nodes, int index) {
  UnfoldedPlan plan;
  plan.ok = true;
  for (int i = index; nodes[i].parent >= 0; i = nodes[i].parent) {
    plan.faces.push_back(nodes[i].footprint.face);
    plan.centres.push_back(circumcentre(nodes[i].footprint));
  }
  std::reverse(plan.faces.begin(), plan.faces.end());
  std::reverse(plan.centres.begin(), plan.centres.end());
  return plan;
}

using UnfoldedOpen = std::priority_queue<std::pair<int, int>, std::vector<std::pair<int, int>>,
                                         std::greater<std::pair<int, int>>>;  ///< rolls, node index

/// Pushes node `index`'s successors over allowed, free rolls whose cells are not taken yet; false
/// when the search holds `max_states` states.
template <class RollTest>
bool pushSuccessors(const Tensegrity& t, const RollTest& roll_free, int index, long max_states,
                    FootprintCells* cells, std::vector<UnfoldedNode>* nodes, UnfoldedOpen* open) {
  const UnfoldedNode node = (*nodes)[index];
  for (int k = 0; k < 3; ++k) {
    const int to = t.neighbours(node.footprint.face)[k].face;
    if (!transitionAllowed(t, node.footprint.face, to)) continue;
    const Footprint next = unfold(t, node.footprint, k);
    if (!roll_free(node.footprint, k, next) || !cells->claim(next)) continue;
    if (static_cast<long>(nodes->size()) >= max_states) return false;
    nodes->push_back({next, node.rolls + 1, index});
    open->push({node.rolls + 1, static_cast<int>(nodes->size()) - 1});
  }
  return true;
}

/// Dijkstra over unfolded footprints (cost = rolls; ties: first generated), restricted transitions,
/// merged states, a roll test `roll_free(from, k, to)` (the peer: UnfoldedClearance::rollFree);
/// stops at the first goal footprint popped, when no state is left, at the termination or after
/// `max_states` states.
template <class RollTest>
UnfoldedPlan unfoldedDijkstra(const Tensegrity& t, const RollTest& roll_free, const Aabb& bounds,
                              const Footprint& start, const rolling::RollGoal& goal, double cell_m,
                              long max_states, const Termination& termination) {
  FootprintCells cells(bounds, cell_m);
  std::vector<UnfoldedNode> nodes{{start, 0, -1}};
  cells.claim(start);
  UnfoldedOpen open;
  open.push({0, 0});
  long expansions = 0;
  bool room = true;
  while (room && !open.empty() && !(expansions % 256 == 0 && termination.expired())) {
    const int index = open.top().second;
    open.pop();
    if (goal.reached(planarOf(nodes[index].footprint))) {
      UnfoldedPlan plan = tracePlan(nodes, index);
      plan.expansions = expansions;
      return plan;
    }
    room = pushSuccessors(t, roll_free, index, max_states, &cells, &nodes, &open);
    ++expansions;
  }
  UnfoldedPlan plan;
  plan.exhausted = room && open.empty();  // a full table may have dropped a successor
  plan.expansions = expansions;
  return plan;
}

}  // namespace tensegrone::bench
