#include "tensegrone/rolling/detail/takeoff_search.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace tensegrone::rolling {
namespace {

struct GraphNode {
  PlanarState state;
  int parent = -1;
  std::vector<PlanarState> edge;  ///< states after each roll from the parent
  std::vector<std::string> primitives;
  std::vector<bool> tabu;  ///< CtrlTabu: controls already tried from this node
  int untried = 0;
};

std::tuple<long, long, long, int> cell(const PlanarState& s) {
  return {std::lround(s.xy.x() / 0.01), std::lround(s.xy.y() / 0.01), std::lround(rad2deg(s.yaw)),
          s.face};
}

class TakeoffGraph {
 public:
  TakeoffGraph(const RollSpace& space, const RollGoal& goal, const PlanarState& start,
               const TakeoffOptions& s, Rng& rng)
      : space_(space),
        goal_(goal),
        s_(s),
        rng_(rng),
        face_dist_(faceDistances(space.tensegrity(), goal.faces)),
        f1_(start.xy),
        major_((start.xy - goal.xy).norm() + 2.0 * (goal.tolerance + s.ellipse_slack)) {
    add(start, -1, {}, {});
  }

  /// One iteration of Alg. 10: choose a control at the current node (greedy toward the goal with
  /// its face requirement, or random), put it on the node's tabu list, and roll it; a roll that
  /// collides or leaves the ellipse goes to the out-of-range list (stays tabu). Returns the goal
  /// node, or -1.
  int iterate() {
    if (nodes_[now_].untried == 0 && !backtrack()) return -2;
    GraphNode& n = nodes_[now_];
    const auto& controls = space_.library().controls(n.state.face);
    int u = -1;
    if (rng_.uniform01() < s_.random) {
      int k = static_cast<int>(rng_.uniformInt(static_cast<std::uint64_t>(n.untried)));
      for (int i = 0; i < static_cast<int>(controls.size()) && u < 0; ++i)
        if (!n.tabu[i] && k-- == 0) u = i;
    } else {
      const auto sc = [&](const PlanarState& x, int rolls) {
        return score(x) + 0.05 * space_.tensegrity().rodLength() * rolls;
      };
      u = lookahead(space_.library(), n.state, -1, 4, n.tabu, sc);
    }
    n.tabu[u] = true;
    --n.untried;
    std::vector<PlanarState> states;
    const PlanarState from = n.state;
    if (!space_.apply(from, controls[u], &states)) return -1;  // collides: out of range
    for (const PlanarState& x : states)
      if (!inEllipse(x.xy)) return -1;
    for (std::size_t k = 0; k < states.size(); ++k)
      if (goal_.reached(states[k])) {  // a goal part-way through a primitive: stop there
        states.resize(k + 1);
        break;
      }
    if (!seen_.insert(cell(states.back())).second) return -1;  // merged with a known state
    std::vector<std::string> names(states.size(),
                                   space_.library().primitives()[controls[u].primitive].name);
    if (states.size() < controls[u].faces.size()) {  // cut short: label each roll by its own kind
      for (std::size_t k = 0; k < states.size(); ++k) {
        const int before = k == 0 ? from.face : states[k - 1].face;
        names[k] = toString(space_.tensegrity().findRoll(before, states[k].face)->kind);
      }
    }
    add(states.back(), now_, states, names);
    now_ = static_cast<int>(nodes_.size()) - 1;
    return goal_.reached(states.back()) ? now_ : -1;
  }

  RolledPath pathTo(int g) const { return rolling::pathTo(nodes_, g); }
  int size() const { return static_cast<int>(nodes_.size()); }

 private:
  void add(const PlanarState& s, int parent, std::vector<PlanarState> edge,
           std::vector<std::string> prims) {
    GraphNode n;
    n.state = s;
    n.parent = parent;
    n.edge = std::move(edge);
    n.primitives = std::move(prims);
    n.untried = static_cast<int>(space_.library().controls(s.face).size());
    n.tabu.assign(n.untried, false);
    nodes_.push_back(std::move(n));
    seen_.insert(cell(s));
  }

  /// Greedy score: the gap still to cover plus the rolls still needed to reach a required face.
  double score(const PlanarState& s) const {
    const double face_rolls = goal_.faceOk(s.face) ? 0.0 : face_dist_[s.face];
    return goal_.gap(s.xy) + 0.3 * space_.tensegrity().rodLength() * std::max(face_rolls, 0.0);
  }

  bool inEllipse(const Vec2& p) const { return (p - f1_).norm() + (p - goal_.xy).norm() <= major_; }

  /// The tabu lists are exhausted here: move to a node that still has untried controls, the best
  /// scored one or (sometimes) a random one.
  bool backtrack() {
    std::vector<int> open;
    for (int i = 0; i < size(); ++i)
      if (nodes_[i].untried > 0) open.push_back(i);
    if (open.empty()) return false;
    if (rng_.uniform01() < s_.random) {
      now_ = open[rng_.uniformInt(open.size())];
      return true;
    }
    now_ = *std::min_element(open.begin(), open.end(), [&](int a, int b) {
      return score(nodes_[a].state) < score(nodes_[b].state);
    });
    return true;
  }

  const RollSpace& space_;
  const RollGoal& goal_;
  const TakeoffOptions& s_;
  Rng& rng_;
  std::vector<int> face_dist_;
  Vec2 f1_;
  double major_;
  std::vector<GraphNode> nodes_;
  std::set<std::tuple<long, long, long, int>> seen_;
  int now_ = 0;
};

}  // namespace

TakeoffResult takeoffSearch(const RollSpace& space, const PlanarState& start, const RollGoal& goal,
                            const TakeoffOptions& options, Rng& rng,
                            const Termination& termination) {
  TakeoffResult r;
  if (goal.reached(start)) {
    r.ok = true;
    r.path.states = {start};
    r.stopped_by = StopReason::kNone;
    return r;
  }
  TakeoffGraph g(space, goal, start, options, rng);
  for (; r.iterations < options.iterations; ++r.iterations) {
    if ((r.iterations & 15) == 0 && termination.expired()) {
      r.stopped_by = termination.reason();
      break;
    }
    const int hit = g.iterate();
    if (hit == -2) break;  // every control of every node tried
    if (hit >= 0) {
      r.ok = true;
      r.path = g.pathTo(hit);
      r.stopped_by = StopReason::kNone;
      break;
    }
  }
  r.nodes = g.size();
  return r;
}

}  // namespace tensegrone::rolling
