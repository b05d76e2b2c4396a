#include "tensegrone/rolling/detail/sst.hpp"

#include "tensegrone/rolling/detail/lookahead.hpp"

#include <algorithm>
#include <limits>

namespace tensegrone::rolling {
namespace {

/// Look-ahead of the greedy primitive choice, in rolls.
constexpr int kHorizon = 4;

struct TreeNode {
  PlanarState state;
  int cost = 0;  ///< rolls from the start
  int parent = -1;
  int children = 0;
  bool active = true;
  bool alive = true;
  std::vector<PlanarState> edge;  ///< states after each roll from the parent (last = state)
  std::vector<std::string> primitives;
};

struct Witness {
  Vec2 xy;
  int rep = -1;
};

/// A polyline in the plane with arc-length lookup (Alg. 7's GuidingPath).
class Guide {
 public:
  explicit Guide(std::vector<Vec2> points) : p_(std::move(points)) {
    cum_.push_back(0.0);
    for (std::size_t i = 1; i < p_.size(); ++i)
      cum_.push_back(cum_.back() + (p_[i] - p_[i - 1]).norm());
  }
  double length() const { return cum_.back(); }
  Vec2 at(double s) const {
    s = std::clamp(s, 0.0, length());
    std::size_t i = 1;
    while (i + 1 < p_.size() && cum_[i] < s) ++i;
    const double seg = cum_[i] - cum_[i - 1];
    const double u = seg > 0.0 ? (s - cum_[i - 1]) / seg : 0.0;
    return p_[i - 1] + u * (p_[i] - p_[i - 1]);
  }
  /// Arc length of the guide point nearest to q.
  double project(const Vec2& q) const {
    double best_d = std::numeric_limits<double>::infinity(), best_s = 0.0;
    for (std::size_t i = 1; i < p_.size(); ++i) {
      const Vec2 d = p_[i] - p_[i - 1];
      const double len2 = d.squaredNorm();
      const double u = len2 > 0.0 ? std::clamp((q - p_[i - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
      const double dist = (p_[i - 1] + u * d - q).norm();
      if (dist < best_d) {
        best_d = dist;
        best_s = cum_[i - 1] + u * std::sqrt(len2);
      }
    }
    return best_s;
  }

 private:
  std::vector<Vec2> p_;
  std::vector<double> cum_;
};

class SstTree {
 public:
  SstTree(const RollSpace& space, const RollGoal& region, const std::vector<Vec2>& guide,
          const Aabb& box, const SstOptions& s, Rng& rng)
      : space_(space), region_(region), guide_(guide), box_(box), s_(s), rng_(rng) {}

  void init(const PlanarState& start) {
    nodes_.push_back(TreeNode{start, 0, -1, 0, true, true, {}, {}});
    witnesses_.push_back({start.xy, 0});
    progress_ = guide_.project(start.xy);
    if (region_.reached(start)) goals_.push_back(0);
  }

  /// One iteration of Alg. 9 (lines 5-14).
  void iterate(int t) {
    const Vec2 x_rand = randSel(t);
    const int selected = bestNear(x_rand);
    TreeNode branch;
    if (!propagate(selected, x_rand, &branch)) return;
    const int w = findWitness(branch.state.xy);
    const int rep = w >= 0 ? witnesses_[w].rep : -1;
    if (rep >= 0 && nodes_[rep].alive && nodes_[rep].cost <= branch.cost) return;  // BetterRep
    const int id = static_cast<int>(nodes_.size());
    ++nodes_[selected].children;
    nodes_.push_back(std::move(branch));
    if (w < 0) {
      witnesses_.push_back({nodes_[id].state.xy, id});
    } else {
      if (rep >= 0) prune(rep);
      witnesses_[w].rep = id;
    }
    progress_ = std::max(progress_, guide_.project(nodes_[id].state.xy));
    if (region_.reached(nodes_[id].state)) goals_.push_back(id);
  }

  bool solved() const { return !goals_.empty(); }

  SstResult result() const {
    SstResult r;
    std::vector<int> goals;
    for (int g : goals_)
      if (nodes_[g].alive) goals.push_back(g);
    std::stable_sort(goals.begin(), goals.end(),
                     [&](int a, int b) { return nodes_[a].cost < nodes_[b].cost; });
    for (int g : goals) {
      if (r.paths.size() >= 8) break;
      r.paths.push_back(pathTo(nodes_, g));
    }
    r.ok = !r.paths.empty();
    for (const TreeNode& n : nodes_) r.tree_size += n.alive;
    return r;
  }

 private:
  /// Alg. 7: guide-path sampling while t <= leadT, else uniform over the surface. The guide point
  /// is taken a random step ahead of the tree's progress along the guide (the paper ties it to the
  /// iteration count; tying it to progress lets the first solution come after few iterations).
  Vec2 randSel(int t) {
    if (rng_.uniform01() < s_.goal_bias) return region_.xy;
    if (t <= s_.lead_t) {
      const double ahead = progress_ + rng_.uniform(0.0, 2.0 * s_.step_prop);
      const Vec2 curr_p = guide_.at(ahead);
      const double theta = rng_.uniform(0.0, 2.0 * kPi);
      const double r = rng_.uniform01() * s_.guide_radius;
      return curr_p + r * Vec2(std::cos(theta), std::sin(theta));
    }
    // y first: argument order is unspecified; gcc's order kept so every compiler plans the same.
    const double y = rng_.uniform(box_.min.y(), box_.max.y());
    const double x = rng_.uniform(box_.min.x(), box_.max.x());
    return Vec2(x, y);
  }

  /// Best-near selection: the cheapest active node within delta_BN, else the nearest active node.
  int bestNear(const Vec2& x) const {
    int best = -1, nearest = -1;
    double nearest_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(nodes_.size()); ++i) {
      const TreeNode& n = nodes_[i];
      if (!n.alive || !n.active) continue;
      const double d = (n.state.xy - x).norm();
      if (d < nearest_d) {
        nearest_d = d;
        nearest = i;
      }
      if (d <= s_.delta_bn && (best < 0 || n.cost < nodes_[best].cost)) best = i;
    }
    return best >= 0 ? best : nearest;
  }

  /// Alg. 8: greedy primitive propagation toward x_tg, a random step Step_prop from the selected
  /// node in the direction of x_rand, for a random number of primitives (1..max_steps).
  bool propagate(int selected, const Vec2& x_rand, TreeNode* out) {
    const PlanarState& from = nodes_[selected].state;
    const Vec2 dir = x_rand - from.xy;
    const double step = std::min(dir.norm(), rng_.uniform(0.5, 1.0) * s_.step_prop);
    const double theta = std::atan2(dir.y(), dir.x());
    const Vec2 x_tg = from.xy + step * Vec2(std::cos(theta), std::sin(theta));
    const double target_dist = (x_tg - from.xy).norm();
    const int t = 1 + static_cast<int>(
                          rng_.uniformInt(static_cast<std::uint64_t>(std::max(1, s_.max_steps))));
    PlanarState cur = from;
    int prev_face = nodes_[selected].edge.size() > 1
                        ? nodes_[selected].edge[nodes_[selected].edge.size() - 2].face
                    : nodes_[selected].parent >= 0 ? nodes_[nodes_[selected].parent].state.face
                                                   : -1;
    *out = TreeNode{};
    for (int i = 0; i < t; ++i) {
      std::vector<PlanarState> states;
      const Control* c = stepDirec(cur, prev_face, x_tg, &states);
      if (c == nullptr) break;
      prev_face = states.size() > 1 ? states[states.size() - 2].face : cur.face;
      for (const PlanarState& x : states) {
        out->edge.push_back(x);
        out->primitives.push_back(space_.library().primitives()[c->primitive].name);
      }
      cur = states.back();
      const double curr_dist = (x_tg - cur.xy).norm();
      if (curr_dist <= s_.delta_e || curr_dist > s_.delta_e + target_dist) break;
    }
    if (out->edge.empty()) return false;
    out->state = cur;
    out->parent = selected;
    out->cost = nodes_[selected].cost + static_cast<int>(out->edge.size());
    return true;
  }

  /// StepDirec: the valid control that begins the best short sequence toward x_tg (look-ahead of
  /// kHorizon rolls; each roll costs a little so that shorter ways win).
  const Control* stepDirec(const PlanarState& s, int prev_face, const Vec2& x_tg,
                           std::vector<PlanarState>* states) {
    const auto& controls = space_.library().controls(s.face);
    std::vector<bool> excluded(controls.size(), false);
    // Best average progress per roll toward x_tg; reaching it (within delta_e) beats any progress.
    const double d0 = (s.xy - x_tg).norm();
    const auto score = [&](const PlanarState& x, int rolls) {
      const double d = (x.xy - x_tg).norm();
      if (d <= s_.delta_e) return -1e6 + rolls;
      return rolls == 0 ? 0.0 : (d - d0) / rolls;
    };
    const std::vector<double> scores =
        detail::lookaheadScores(space_.library(), s, prev_face, kHorizon, score);
    for (;;) {
      const int i = bestControl(scores, excluded);
      if (i < 0) return nullptr;
      if (space_.apply(s, controls[i], states)) return &controls[i];
      excluded[i] = true;
    }
  }

  int findWitness(const Vec2& xy) const {
    int best = -1;
    double best_d = s_.delta_s;
    for (int i = 0; i < static_cast<int>(witnesses_.size()); ++i) {
      const double d = (witnesses_[i].xy - xy).norm();
      if (d <= best_d) {
        best_d = d;
        best = i;
      }
    }
    return best;
  }

  /// SST pruning: the displaced representative becomes inactive; inactive leaves are removed, up
  /// the tree while their parents become inactive leaves.
  void prune(int rep) {
    nodes_[rep].active = false;
    int i = rep;
    while (i > 0 && nodes_[i].alive && !nodes_[i].active && nodes_[i].children == 0 && !isGoal(i)) {
      nodes_[i].alive = false;
      const int p = nodes_[i].parent;
      --nodes_[p].children;
      i = p;
    }
  }

  bool isGoal(int i) const { return std::find(goals_.begin(), goals_.end(), i) != goals_.end(); }

  const RollSpace& space_;
  const RollGoal& region_;
  Guide guide_;
  Aabb box_;
  const SstOptions& s_;
  Rng& rng_;
  std::vector<TreeNode> nodes_;
  std::vector<Witness> witnesses_;
  std::vector<int> goals_;
  double progress_ = 0.0;
};

}  // namespace

SstResult sst(const RollSpace& space, const PlanarState& start, const RollGoal& region,
              const std::vector<Vec2>& guide, const Aabb& sample_box, const SstOptions& options,
              Rng& rng, const Termination& termination) {
  std::vector<Vec2> g = guide;
  if (g.size() < 2) g = {start.xy, region.xy};
  SstTree tree(space, region, g, sample_box, options, rng);
  tree.init(start);
  int it = 0, until = options.iterations;
  StopReason stopped = StopReason::kBudget;
  for (; it < until; ++it) {
    if ((it & 15) == 0 && termination.expired()) {
      stopped = termination.reason();
      break;
    }
    const bool before = tree.solved();
    tree.iterate(it);
    if (!before && tree.solved()) until = std::min(until, it + 1 + options.refine_iterations);
  }
  SstResult r = tree.result();
  r.iterations = it;
  r.stopped_by = stopped;
  return r;
}

}  // namespace tensegrone::rolling
