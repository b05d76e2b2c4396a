#include "tensegrone/roadmap/visibility_roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "tensegrone/roadmap/sampler.hpp"
#include "tensegrone/roadmap/uvd.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::roadmap {
namespace {

/// Radius queries over a growing set of guards: a grid of square columns (x, y) at least the
/// visibility radius wide over the bounds, so a query looks only at the 3 x 3 columns around it.
/// A guard's cost no longer grows with the guards of the whole world (a k-d tree rebuilt as guards
/// were added, plus a scan of the newest: up to half of them per sample). The same guards, in the
/// same order, as any exact radius query.
class GuardIndex {
 public:
  GuardIndex(const Aabb& bounds, double radius) : origin_(bounds.min.head<2>()) {
    const Vec2 size = (bounds.max - bounds.min).head<2>();
    // At most kMaxColumns a side: a radius small against the world costs only a wider column.
    const double cell = std::max({radius, size.x() / kMaxColumns, size.y() / kMaxColumns, 1e-9});
    inv_cell_ = 1.0 / cell;
    nx_ = std::max(1, static_cast<int>(std::ceil(size.x() * inv_cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(size.y() * inv_cell_)));
    columns_.resize(static_cast<std::size_t>(nx_) * ny_);
  }
  void add(const Vec3& p) {
    const auto i = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    columns_[static_cast<std::size_t>(row(p.y())) * nx_ + column(p.x())].push_back(i);
  }
  /// found := (guard, squared distance) within radius r, nearest first, ties by guard number.
  /// @pre r is at most the radius the index was made for.
  void within(const Vec3& q, double r, std::vector<std::pair<std::uint32_t, double>>& found) const {
    found.clear();
    const int cx = column(q.x()), cy = row(q.y());
    for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x)
        for (std::uint32_t i : columns_[static_cast<std::size_t>(y) * nx_ + x]) {
          const double d2 = (points_[i] - q).squaredNorm();
          if (d2 <= r * r) found.emplace_back(i, d2);
        }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second < b.second : a.first < b.first;
    });
  }

 private:
  static constexpr int kMaxColumns = 2048;
  int column(double x) const {
    const double c = std::floor((x - origin_.x()) * inv_cell_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
  }
  int row(double y) const {
    const double c = std::floor((y - origin_.y()) * inv_cell_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(ny_ - 1)));
  }
  Vec2 origin_;
  double inv_cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<Vec3> points_;
  std::vector<std::vector<std::uint32_t>> columns_;
};

/// Connected components of the roadmap (guards joined through bridges), by union-find.
class Components {
 public:
  void add() { parent_.push_back(static_cast<int>(parent_.size())); }
  int find(int n) {
    while (parent_[n] != n) n = parent_[n] = parent_[parent_[n]];
    return n;
  }
  /// Joins the components of a and b; true when they were apart.
  bool join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

 private:
  std::vector<int> parent_;
};

/// A guard the sample sees, with the link from the sample to it.
struct VisibleGuard {
  int node = 0;
  double distance = 0.0;
  const Link* link = nullptr;
};

/// One bridge between two guards a < b through `node`, with its local path a -> node -> b.
struct BridgeRecord {
  int node = 0;
  int a = 0;
  int b = 0;
  Link to_node;                  ///< a -> node
  Link from_node;                ///< node -> b
  std::vector<Vec3> uvd_points;  ///< the path at t = 0, delta_t, ..., 1 (Alg. 4, line 6)
  double length = 0.0;
};

class RoadmapBuilder {
 public:
  RoadmapBuilder(const ModeVisibility& visibility, const RoadmapSettings& settings)
      : visibility_(visibility),
        settings_(settings),
        index_(visibility.world().bounds(), settings.visibility_radius) {}

  void addGuard(const Vec3& position, SurfaceId label) {
    guards_.push_back(addNode(position, label, NodeKind::kGuard));
    index_.add(position);
    progressed_ = true;
  }

  /// True when a guard was added or two components were joined since the last call (the
  /// stopping rule's notion of progress).
  bool progressed() { return std::exchange(progressed_, false); }
  /// The start (node 0) and the goal (node 1) lie in one component of the joint graph.
  bool startMeetsGoal() { return components_.find(0) == components_.find(1); }
  /// The terrestrial graph joins start and goal (when the rule waits for it, else true).
  bool terrestrialMeets(bool waits) {
    return !waits || ground_components_.find(0) == ground_components_.find(1);
  }

  // Alg. 2 (visual node determination) for one sample, then Alg. 3 for a bridge candidate.
  // Links are tested lazily, with the same outcome as testing every guard first: the nearest
  // same-space guard the sample sees is found first (none: the sample is a guard, whatever else it
  // sees); then each other guard in reach, nearest first, is offered as a bridge partner (its link
  // tested by the bridge update).
  // A same-space guard found unseen in the first pass stays unseen: it is skipped in the second
  // (an unseen partner changes nothing in Alg. 3).
  void process(const LabeledSample& q) {
    index_.within(q.position, settings_.visibility_radius, near_);
    std::optional<VisibleGuard> same;
    std::size_t tested = 0;  // near_[0, tested) were tested in the first pass
    for (; tested < near_.size() && !same; ++tested) {
      const auto& [i, d2] = near_[tested];
      const RoadmapNode& g = nodes_[guards_[i]];
      if (g.label != q.label) continue;
      if (visibility_.linkShapeInto(q.position, q.label, g.position, g.label, same_link_) &&
          visibility_.clear(same_link_, q.label, g.label)) {
        same = VisibleGuard{guards_[i], std::sqrt(d2), &same_link_};
      }
    }
    if (!same) {
      addGuard(q.position, q.label);
      return;
    }
    int q_node = -1;
    for (std::size_t n = 0; n < near_.size(); ++n) {
      const auto& [i, d2] = near_[n];
      const int node = guards_[i];
      if (node == same->node) continue;
      const RoadmapNode& g = nodes_[node];
      if (n < tested && g.label == q.label) continue;  // tested above: unseen
      if (visibility_.linkShapeInto(q.position, q.label, g.position, g.label, shape_))
        updateBridge(q, *same, VisibleGuard{node, std::sqrt(d2), &shape_}, q_node);
    }
  }

  Roadmap finish() const;

 private:
  int addNode(const Vec3& position, SurfaceId label, NodeKind kind) {
    nodes_.push_back({position, label, kind});
    components_.add();
    ground_components_.add();
    return static_cast<int>(nodes_.size() - 1);
  }

  // Alg. 3 (bridge node update) for the pair (nearest same-space guard, other guard); `other`
  // holds the shape of the link to the other guard, untested so far. The candidate's path
  // a -> q -> b and its UVD points go to reused buffers: a record is built only when the candidate
  // is kept.
  void updateBridge(const LabeledSample& q, const VisibleGuard& same, const VisibleGuard& other,
                    int& q_node) {
    const int a = std::min(same.node, other.node);
    const int b = std::max(same.node, other.node);
    const VisibleGuard& to_a = same.node == a ? same : other;
    const VisibleGuard& to_b = same.node == a ? other : same;
    // Unseen, the candidate changes nothing whatever the UVD tests say: the link test (exact
    // segments) goes before them (the UVD lines cost more).
    if (!visibility_.clear(*other.link, q.label, nodes_[other.node].label)) return;
    const auto found = bridges_by_pair_.find({a, b});
    if (found != bridges_by_pair_.end()) {
      if (inKnownClass(q, found->second, *to_a.link, *to_b.link, q_node)) return;
    } else {
      candidatePoints(to_a.link->polyline, to_b.link->polyline);
    }
    addBridge(q, a, b, *to_a.link, *to_b.link, q_node);
  }

  // Alg. 3, lines 4-12 for a seen candidate: true when a bridge of the same label in `shared` is in
  // its deformation class (Alg. 4), replaced by the candidate when that is shorter. Leaves the
  // candidate's UVD points in points_ otherwise.
  bool inKnownClass(const LabeledSample& q, const std::vector<int>& shared, const Link& q_to_a,
                    const Link& q_to_b, int& q_node) {
    const double length = candidatePoints(q_to_a.polyline, q_to_b.polyline);
    for (int r : shared) {
      BridgeRecord& existing = records_[r];
      if (nodes_[existing.node].label != q.label) continue;  // Alg. 4, line 2: not the same type
      if (!deformable(existing)) continue;
      if (length < existing.length) {  // Alg. 3, l. 10-11: the shorter stays
        existing.node = nodeOf(q, q_node);
        setLinks(existing, q_to_a, q_to_b);
        existing.uvd_points.swap(points_);
        existing.length = length;
      }
      return true;
    }
    return false;
  }

  // A new bridge between guards a < b through the sample (its UVD points in points_), joining
  // their components.
  void addBridge(const LabeledSample& q, int a, int b, const Link& q_to_a, const Link& q_to_b,
                 int& q_node) {
    BridgeRecord record;
    record.a = a;
    record.b = b;
    record.node = nodeOf(q, q_node);
    setLinks(record, q_to_a, q_to_b);
    record.length = length_;
    record.uvd_points.swap(points_);
    if (components_.join(a, b)) progressed_ = true;
    const bool rolled = q.label != kAir && nodes_[a].label != kAir &&
                        nodes_[b].label != kAir;  // surface links are roll links
    if (rolled && ground_components_.join(a, b)) progressed_ = true;
    bridges_by_pair_[{a, b}].push_back(static_cast<int>(records_.size()));
    records_.push_back(std::move(record));
  }

  static void setLinks(BridgeRecord& record, const Link& to_a, const Link& to_b) {
    record.to_node = reversed(to_a);
    record.from_node = to_b;
  }

  /// The candidate's path a -> q -> b (the link q -> a backwards, then q -> b) into path_, its UVD
  /// points into points_; returns (and keeps in length_) its length.
  double candidatePoints(const Polyline& q_to_a, const Polyline& q_to_b) {
    path_.assign(q_to_a.rbegin(), q_to_a.rend());
    path_.insert(path_.end(), q_to_b.begin() + 1, q_to_b.end());
    length_ = pointsAtSteps(path_, settings_.uvd_delta_t, points_);
    return length_;
  }

  /// Alg. 4, lines 6-13 between the candidate (points_) and a bridge of the same two guards: the
  /// lines at t = 0 and 1 join a guard to itself, a free configuration, and are not tested.
  bool deformable(const BridgeRecord& existing) const {
    const auto line_free = [this](const Vec3& a, const Vec3& b) {
      return visibility_.deformationLineFree(a, b, settings_.uvd_delta_c);
    };
    return uvdDeformableByPoints(points_, existing.uvd_points, line_free, true);
  }

  int nodeOf(const LabeledSample& q, int& q_node) {
    if (q_node < 0) q_node = addNode(q.position, q.label, NodeKind::kBridge);
    return q_node;
  }

  const ModeVisibility& visibility_;
  const RoadmapSettings& settings_;
  GuardIndex index_;
  std::vector<RoadmapNode> nodes_;
  std::vector<int> guards_;  ///< node index of each point of cloud_
  std::vector<BridgeRecord> records_;
  std::map<std::pair<int, int>, std::vector<int>> bridges_by_pair_;
  Components components_;
  Components ground_components_;  ///< joined by roll links only (the terrestrial graph)
  bool progressed_ = false;
  std::vector<std::pair<std::uint32_t, double>> near_;  ///< reused by process()
  Link same_link_;            ///< the link to the nearest same-space guard seen (reused)
  Link shape_;                ///< the link shape to another guard (reused)
  Polyline path_;             ///< the candidate's path (reused)
  std::vector<Vec3> points_;  ///< the candidate's UVD points (reused)
  double length_ = 0.0;       ///< the candidate's length
};

RoadmapEdge makeEdge(int a, int b, const Link& link, const EnergyModel& energy) {
  RoadmapEdge e;
  e.a = a;
  e.b = b;
  e.mode = link.kind == LinkKind::kRoll ? Mode::kRoll : Mode::kFly;
  e.polyline = link.polyline;
  e.cost = travelCost(link.kind, link.polyline, energy);
  const Link back = reversed(link);
  e.reverse_cost = travelCost(back.kind, back.polyline, energy);
  return e;
}

// Keeps the guards and the bridges that still connect a pair, renumbered in creation order.
Roadmap RoadmapBuilder::finish() const {
  std::vector<int> renumber(nodes_.size(), -1);
  for (int g : guards_) renumber[g] = 0;
  for (const BridgeRecord& r : records_) renumber[r.node] = 0;
  Roadmap out;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (renumber[i] < 0) continue;
    renumber[i] = static_cast<int>(out.nodes.size());
    out.nodes.push_back(nodes_[i]);
  }
  const EnergyModel& energy = visibility_.query().energy;
  std::set<std::pair<int, int>> seen;
  const auto add = [&](int a, int b, const Link& link) {
    if (!seen.insert({std::min(a, b), std::max(a, b)}).second) return;
    out.edges.push_back(makeEdge(renumber[a], renumber[b], link, energy));
  };
  for (const BridgeRecord& r : records_) {
    add(r.a, r.node, r.to_node);
    add(r.node, r.b, r.from_node);
  }
  return out;
}

/// A caller's stop stays a stop; any clock's expiry is the deadline.
StopReason stoppedBy(StopReason reason) {
  return reason == StopReason::kStopRequested ? StopReason::kStopRequested : StopReason::kDeadline;
}

/// The stopping rule of visibility PRMs (Simeon et al.): M = stall_draws consecutive draws that
/// added no guard and joined no two components say the spaces are covered and connected about as
/// well as more draws would make them; it applies after min_samples draws.
bool stalls(const RoadmapSettings& settings, int draws, int stalled) {
  return settings.stall_draws > 0 && draws >= settings.min_samples &&
         stalled >= settings.stall_draws;
}

/// A rolling robot whose terrestrial graph does not yet join start and goal waits this many times
/// longer: a flight found early must not stop sampling before a cheaper roll through a narrow
/// passage is found, yet ground that never connects (a wall) must not cost the whole budget.
constexpr int kTerrestrialWait = 4;

}  // namespace

bool waitsForTerrestrialJoin(const world::World& world, const RoadmapQuery& query) {
  return query.can_roll && query.start_surface != kAir && query.goal_surface != kAir &&
         world.surface(query.start_surface) == world.surface(query.goal_surface);
}

namespace {
int budgetOfVolume(const RoadmapSettings& settings, double volume) {
  const double scaled = std::ceil(std::max(0.0, settings.samples_per_m3) * volume);
  const double wanted = std::max(static_cast<double>(settings.min_samples), scaled);
  return static_cast<int>(std::min(wanted, static_cast<double>(settings.max_samples)));
}
}  // namespace

int sampleBudget(const RoadmapSettings& settings, const Aabb& bounds) {
  return budgetOfVolume(settings, (bounds.max - bounds.min).prod());
}

double regionArea(const Aabb& bounds, const RoadmapRegion& region) {
  const Vec3 size = bounds.max - bounds.min;
  const double rectangle = size.x() * size.y();
  if (region.whole_world) return rectangle;
  // The corridor's part inside the bounds, counted on a lattice of kAreaLattice x kAreaLattice
  // points over its bounding box (exact enough for a budget; the same on every build).
  const double w = region.half_width;
  const Vec2 lo = region.a.cwiseMin(region.b) - Vec2(w, w);
  const Vec2 hi = region.a.cwiseMax(region.b) + Vec2(w, w);
  const Vec2 step = (hi - lo) / kAreaLattice;
  int inside = 0;
  for (int j = 0; j < kAreaLattice; ++j)
    for (int i = 0; i < kAreaLattice; ++i) {
      const Vec2 p = lo + Vec2((i + 0.5) * step.x(), (j + 0.5) * step.y());
      inside += p.x() >= bounds.min.x() && p.x() <= bounds.max.x() && p.y() >= bounds.min.y() &&
                p.y() <= bounds.max.y() && region.contains(p);
    }
  return std::min(rectangle, inside * step.x() * step.y());
}

int sampleBudget(const RoadmapSettings& settings, const Aabb& bounds, const RoadmapRegion& region) {
  if (region.whole_world) return sampleBudget(settings, bounds);
  return budgetOfVolume(settings, regionArea(bounds, region) * (bounds.max - bounds.min).z());
}

RoadmapRegion queryRegion(const Aabb& bounds, const RoadmapQuery& query, double margin) {
  RoadmapRegion r;
  if (!(margin > 0.0)) return r;
  r.whole_world = false;
  r.a = query.start.head<2>();
  r.b = query.goal.head<2>();
  r.half_width = margin;
  // A convex region holds the rectangle when it holds its four corners.
  for (const Vec2& c : {Vec2(bounds.min.x(), bounds.min.y()), Vec2(bounds.max.x(), bounds.min.y()),
                        Vec2(bounds.min.x(), bounds.max.y()), Vec2(bounds.max.x(), bounds.max.y())})
    if (!r.contains(c)) return r;
  return RoadmapRegion{};
}

double firstMargin(const RoadmapSettings& settings, const Aabb& bounds, const RoadmapQuery& query) {
  if (settings.region_margin_m != 0.0) return settings.region_margin_m;  // < 0: none
  const RoadmapRegion r = queryRegion(bounds, query, kAutoRegionMargin);
  const Vec3 size = bounds.max - bounds.min;
  const bool local =
      !r.whole_world && regionArea(bounds, r) <= kAutoRegionShare * size.x() * size.y();
  return local ? kAutoRegionMargin : 0.0;
}

// Alg. 5 (probabilistic roadmap), sampling by Alg. 1.
Roadmap buildVisibilityRoadmap(const ModeVisibility& visibility, const RoadmapSettings& settings,
                               Rng& rng, const Termination& termination) {
  const RoadmapQuery& query = visibility.query();
  RoadmapBuilder builder(visibility, settings);
  builder.addGuard(query.start, query.start_surface);
  builder.addGuard(query.goal, query.goal_surface);
  const Termination t_max = Termination::afterSeconds(settings.max_time_s);
  const LabeledSampler sampler(visibility, settings.theta_local);
  const Aabb& bounds = visibility.world().bounds();
  const bool waits = waitsForTerrestrialJoin(visibility.world(), query);
  double margin = firstMargin(settings, bounds, query);
  RoadmapRegion region = queryRegion(bounds, query, margin);
  std::vector<LabeledSample> samples;
  int total = 0;
  StopReason stopped_by = StopReason::kBudget;
  // One round per region, each with its own budget and stall count; the whole world's round is
  // today's roadmap (its guarantees), so a region only ever adds draws before it.
  for (;;) {
    const int budget = sampleBudget(settings, bounds, region);
    int draws = 0;
    int stalled = 0;  // consecutive draws without progress
    bool ended = false;
    for (; draws < budget; ++draws) {
      if (termination.expired() || t_max.expired()) {
        stopped_by = stoppedBy(termination.expired() ? termination.reason() : t_max.reason());
        ended = true;
        break;
      }
      const bool covered = builder.terrestrialMeets(waits)
                               ? stalls(settings, draws, stalled)
                               : stalls(settings, draws, stalled / kTerrestrialWait);
      if (covered && builder.startMeetsGoal()) {
        stopped_by = StopReason::kStall;
        break;
      }
      samples.clear();
      sampler.draw(rng, samples, region);
      for (const LabeledSample& q : samples) builder.process(q);
      stalled = builder.progressed() ? 0 : stalled + 1;
    }
    total += draws;
    // A region grows while the joint graph (or, where the rule waits for it, the terrestrial one)
    // does not join start and goal: a path may lie outside it.
    const bool found = builder.startMeetsGoal() && builder.terrestrialMeets(waits);
    if (ended || region.whole_world || found) break;
    const int rounds = region.rounds + 1;
    const double grown = margin * settings.region_growth;
    margin = grown > margin ? grown : std::numeric_limits<double>::infinity();
    region = std::isfinite(margin) ? queryRegion(bounds, query, margin) : RoadmapRegion{};
    region.rounds = rounds;
    stopped_by = StopReason::kBudget;
  }
  Roadmap roadmap = builder.finish();
  roadmap.samples = total;
  roadmap.stopped_by = stopped_by;
  roadmap.region = region;
  return roadmap;
}

}  // namespace tensegrone::roadmap
