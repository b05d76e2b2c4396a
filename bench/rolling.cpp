// Rolling legs of 5, 20 and 40 m ending on a takeoff face, on forest- and city-like worlds built
// here (seeded), with the two-stage planner (SST + takeoff-face search), guided by a shortest grid
// path around the obstacles (as the joint planner passes the roadmap's guide) or unguided, and the
// exact reference search. Counters: success over solvable legs (an independent oracle decides the
// failed ones), CPU ms per leg (median, p95), rolls over the bound straight-line / (0.2934 L) (a
// lower bound of geodesic / (0.2934 L)) and over the reference search's rolls.
//
// Environment: TENSEGRONE_BENCH_TIME_S = the planner's safety-net deadline (default 1 s wall);
// TENSEGRONE_BENCH_SETTINGS = "name=value;..." overrides RollingSettings fields (parameter sweeps).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "tensegrone/rolling/rolling_planner.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

WorldSpec makeWorld(bool city, std::uint64_t seed) {
  Rng rng(seed, 77);
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(40, 40, city ? 8 : 5)};
  const int n = city ? 30 : 60;
  for (int i = 0; i < n; ++i) {
    Obstacle o;
    if (city) {
      o.type = ShapeType::kBox;
      o.size = Vec3(rng.uniform(1, 8), rng.uniform(1, 8), rng.uniform(0.5, 6));
      o.center = Vec3(rng.uniform(2, 38), rng.uniform(2, 38), o.size.z() / 2);
      o.yaw_deg = rng.uniform(0, 90);
    } else {
      o.type = ShapeType::kCylinder;
      o.radius = rng.uniform(0.3, 1.0);
      o.center = Vec3(rng.uniform(1, 39), rng.uniform(1, 39), 0);
      o.z_min = 0;
      o.z_max = 5;
    }
    spec.obstacles.push_back(o);
  }
  return spec;
}

struct Leg {
  Pose start;
  Vec2 goal;
};

/// A start and goal `d` apart with room around both (start pose valid, goal 1 m from obstacles).
bool makeLeg(const world::World& w, const Tensegrity& t, double d, Rng& rng, Leg* leg) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec2 a(rng.uniform(2, 38), rng.uniform(2, 38));
    const double th = rng.uniform(-kPi, kPi);
    const Vec2 b = a + d * Vec2(std::cos(th), std::sin(th));
    if ((b.array() < 2).any() || (b.array() > 38).any()) continue;
    if (w.signedDistance(Vec3(a.x(), a.y(), 0.3)) < 1.0 ||
        w.signedDistance(Vec3(b.x(), b.y(), 0.3)) < 1.0)
      continue;
    leg->start = t.restingPose(kGround, 0.0, {0, 9, 10}, a, rng.uniform(-kPi, kPi));
    leg->goal = b;
    return true;
  }
  return false;
}

/// The planner's safety-net deadline: TENSEGRONE_BENCH_TIME_S, default 1 s.
double timeLimit() {
  const char* v = std::getenv("TENSEGRONE_BENCH_TIME_S");
  return v != nullptr ? std::atof(v) : 1.0;
}

/// Default settings with TENSEGRONE_BENCH_SETTINGS ("delta_bn=0.8;delta_s=0.3") applied.
RollingSettings benchSettings() {
  RollingSettings s;
  const char* v = std::getenv("TENSEGRONE_BENCH_SETTINGS");
  if (v == nullptr) return s;
  std::stringstream all(v);
  std::string item;
  while (std::getline(all, item, ';')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) continue;
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    s.visit([&](const char* field, auto& x) {
      using T = std::decay_t<decltype(x)>;
      if (name != field) return;
      if constexpr (std::is_same_v<T, std::string>) {
        x = value;
      } else {
        x = static_cast<T>(std::atof(value.c_str()));
      }
    });
  }
  return s;
}

/// CPU time of this thread, ms (the machine is shared: wall time is noisy).
double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1,
                    static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
}

/// A grid over the ground at the body centre's resting height, 8-connected: the free cells for a
/// centre keeping `radius` from every obstacle (tested at the cell centre, less `slack`).
class CentreGrid {
 public:
  static constexpr double kCell = 0.2;
  CentreGrid(const world::World& w, double z, double radius, double slack) {
    const Aabb& b = w.bounds();
    origin_ = b.min.head<2>();
    nx_ = static_cast<int>((b.max.x() - b.min.x()) / kCell);
    ny_ = static_cast<int>((b.max.y() - b.min.y()) / kCell);
    free_.resize(static_cast<std::size_t>(nx_ * ny_));
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const Vec2 c = centre(i + nx_ * j);
        free_[i + nx_ * j] = w.signedDistanceUpTo(Vec3(c.x(), c.y(), z), radius) >= radius - slack;
      }
  }
  int cellOf(const Vec2& p) const {
    const int i = std::clamp(static_cast<int>((p.x() - origin_.x()) / kCell), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((p.y() - origin_.y()) / kCell), 0, ny_ - 1);
    return i + nx_ * j;
  }
  Vec2 centre(int c) const {
    return origin_ + kCell * Vec2(c % nx_ + 0.5, static_cast<double>(c / nx_) + 0.5);
  }
  bool isFree(int c) const { return free_[c] != 0; }
  /// Dijkstra over free cells from `from` (8-connected); distance per cell, +inf if unreached.
  std::vector<double> distances(int from, std::vector<int>* parent) const {
    std::vector<double> d(free_.size(), std::numeric_limits<double>::infinity());
    parent->assign(free_.size(), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    d[from] = 0;
    open.push({0.0, from});
    while (!open.empty()) {
      const auto [dc, c] = open.top();
      open.pop();
      if (dc > d[c]) continue;
      const int i = c % nx_, j = c / nx_;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
          const int n = a + nx_ * b;
          const double nd = dc + kCell * std::hypot(di, dj);
          if (!isFree(n) || nd >= d[n]) continue;
          d[n] = nd;
          (*parent)[n] = c;
          open.push({nd, n});
        }
    }
    return d;
  }

 private:
  Vec2 origin_;
  int nx_ = 0, ny_ = 0;
  std::vector<char> free_;
};

/// Distance from the centre to the nearest hull face plane: the body contains this ball.
double inRadius(const Tensegrity& t) {
  double r = std::numeric_limits<double>::infinity();
  for (const FaceNodes& f : t.faces()) {
    const Vec3& a = t.nodesBody()[f[0]];
    const Vec3 n = (t.nodesBody()[f[1]] - a).cross(t.nodesBody()[f[2]] - a).normalized();
    r = std::min(r, std::abs(n.dot(a)));
  }
  return r;
}

/// Proof of unsolvability (a conservative flood fill): every valid pose keeps the body's inner
/// ball (radius inRadius) `clearance` from the obstacles, and every obstacle here stands on the
/// ground taller than the bounding radius, so the centre's ground projection keeps inRadius +
/// clearance from every footprint. A cell holding such a point passes the test at its centre less
/// half its diagonal, so the free cells over-approximate the centre's reachable set: when none
/// within the tolerance of the goal is reached from the start, no plan exists.
bool provablyEnclosed(const world::World& w, const Tensegrity& t, double clearance,
                      const Vec2& start, const Vec2& goal, double tolerance, double z) {
  for (const Obstacle& o : w.obstacles())
    if (world::boundingBox(o).min.z() > w.groundHeight() ||
        world::boundingBox(o).max.z() < t.boundingRadius())
      return false;  // the argument needs obstacles the body cannot pass over or under
  const CentreGrid g(w, z, inRadius(t) + clearance, CentreGrid::kCell * std::sqrt(0.5));
  std::vector<int> parent;
  const std::vector<double> d = g.distances(g.cellOf(start), &parent);
  const double reach = tolerance + CentreGrid::kCell;
  for (std::size_t c = 0; c < d.size(); ++c)
    if (d[c] < std::numeric_limits<double>::infinity() &&
        (g.centre(static_cast<int>(c)) - goal).norm() <= reach)
      return false;
  return true;
}

/// A guide polyline: the shortest 8-connected grid path for a centre keeping the bounding radius
/// + clearance (relaxed to the inner radius near tight spots), string-pulled along free cells.
std::vector<Vec3> guidePath(const world::World& w, const Tensegrity& t, double clearance,
                            const Vec2& start, const Vec2& goal, double z) {
  for (const double radius : {t.boundingRadius() + clearance, inRadius(t) + clearance}) {
    const CentreGrid g(w, z, radius, 0.0);
    std::vector<int> parent;
    const int s = g.cellOf(start), e = g.cellOf(goal);
    if (!g.isFree(s) || !g.isFree(e)) continue;
    const std::vector<double> d = g.distances(s, &parent);
    if (!(d[e] < std::numeric_limits<double>::infinity())) continue;
    std::vector<int> cells;
    for (int c = e; c >= 0; c = parent[c]) cells.push_back(c);
    std::reverse(cells.begin(), cells.end());
    const auto visible = [&](const Vec2& a, const Vec2& b) {
      const int n = static_cast<int>((b - a).norm() / (0.5 * CentreGrid::kCell)) + 1;
      for (int k = 0; k <= n; ++k)
        if (!g.isFree(g.cellOf(a + (b - a) * (static_cast<double>(k) / n)))) return false;
      return true;
    };
    std::vector<Vec3> out;
    Vec2 anchor = start;
    for (std::size_t k = 1; k < cells.size(); ++k) {
      if (!visible(anchor, g.centre(cells[k]))) {
        anchor = g.centre(cells[k - 1]);
        out.emplace_back(anchor.x(), anchor.y(), z);
      }
    }
    return out;  // interior points only: the planner adds the start and the goal
  }
  return {};
}

struct Row {
  std::vector<double> cpu_ms, over_bound, over_ref, ref_cpu_ms;
  int legs = 0, solved = 0, enclosed = 0, ref_unsolved = 0, undecided = 0, ref_solved = 0;
};

/// Decides a failed leg: proven enclosed (flood fill), else the reference search with a large
/// budget (a path = solvable; every state expanded = unsolvable at its resolution; else undecided,
/// counted as solvable).
void judgeFailure(const world::World& w, const Tensegrity& t, const TensegritySpec& ts,
                  const rolling::RollRequest& req, Row* row) {
  if (provablyEnclosed(w, t, ts.clearance, req.start.center.head<2>(), req.goal, req.tolerance,
                       req.start.center.z())) {
    ++row->enclosed;
    return;
  }
  RollingSettings rs;
  rs.planner = "reference";
  rs.reference_max_expansions = 600000;
  const rolling::RollingPlanner reference(w, t, ts, rs);
  Rng rng(1);
  const rolling::RollResult ref = reference.plan(req, rng, Termination::afterSeconds(60.0));
  if (!ref.ok && ref.reason == "goal enclosed") {
    ++row->ref_unsolved;
  } else if (!ref.ok) {
    ++row->undecided;
  }
}

void rollingLegs(benchmark::State& state) {
  const bool city = state.range(0) == 1;
  const double d = static_cast<double>(state.range(1));
  const int seeds = static_cast<int>(state.range(2));
  const bool with_reference = state.range(3) == 1;
  const bool guided = state.range(4) == 1;
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  const RollingSettings settings = benchSettings();
  for (auto _ : state) {
    Row row;
    int fail_stage1 = 0, fail_stage2 = 0, fail_time = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const world::World w(makeWorld(city, static_cast<std::uint64_t>(seed)));
      Rng leg_rng(static_cast<std::uint64_t>(seed), 5);
      Leg leg;
      if (!makeLeg(w, t, d, leg_rng, &leg)) continue;
      ++row.legs;
      rolling::RollRequest req;
      req.start = leg.start;
      req.goal = leg.goal;
      req.tolerance = 0.5;
      req.final_faces = t.takeoffFaces(ts);
      if (guided)
        req.guide = guidePath(w, t, ts.clearance, leg.start.center.head<2>(), leg.goal,
                              leg.start.center.z());
      const rolling::RollingPlanner planner(w, t, ts, settings);
      Rng rng(static_cast<std::uint64_t>(seed));
      const double c0 = cpuMs();
      const rolling::RollResult r = planner.plan(req, rng, Termination::afterSeconds(timeLimit()));
      row.cpu_ms.push_back(cpuMs() - c0);
      if (!r.ok) {
        ++(r.reason == "goal enclosed" ? fail_stage1
           : r.reason == "time limit"  ? fail_time
                                       : fail_stage2);
        judgeFailure(w, t, ts, req, &row);
        continue;
      }
      ++row.solved;
      row.over_bound.push_back(r.rolls / ((d - req.tolerance) / (0.2934 * t.rodLength())));
      if (!with_reference) continue;
      RollingSettings rs;
      rs.planner = "reference";
      const rolling::RollingPlanner reference(w, t, ts, rs);
      const double c1 = cpuMs();
      const rolling::RollResult ref = reference.plan(req, rng, Termination::afterSeconds(30.0));
      row.ref_cpu_ms.push_back(cpuMs() - c1);
      if (!ref.ok) continue;
      ++row.ref_solved;
      row.over_ref.push_back(static_cast<double>(r.rolls) / ref.rolls);
    }
    const int unsolvable = row.enclosed + row.ref_unsolved;
    const int solvable = row.legs - unsolvable;
    state.counters["legs"] = row.legs;
    state.counters["unsolvable"] = unsolvable;
    state.counters["unsolvable_floodfill"] = row.enclosed;
    state.counters["undecided"] = row.undecided;
    state.counters["fail_stage1"] = fail_stage1;
    state.counters["fail_stage2"] = fail_stage2;
    state.counters["fail_time"] = fail_time;
    state.counters["success_pct"] = solvable > 0 ? 100.0 * row.solved / solvable : 0.0;
    state.counters["cpu_median_ms"] = percentile(row.cpu_ms, 0.5);
    state.counters["cpu_p95_ms"] = percentile(row.cpu_ms, 0.95);
    state.counters["rolls_over_bound_median"] = percentile(row.over_bound, 0.5);
    state.counters["rolls_over_bound_p95"] = percentile(row.over_bound, 0.95);
    if (with_reference) {
      state.counters["ref_solved"] = row.ref_solved;
      state.counters["ref_cpu_median_ms"] = percentile(row.ref_cpu_ms, 0.5);
      state.counters["rolls_over_ref_median"] = percentile(row.over_ref, 0.5);
      state.counters["rolls_over_ref_max"] = percentile(row.over_ref, 1.0);
    }
  }
}

// Args: city?, leg length m, seeds, with reference?, guided?
BENCHMARK(rollingLegs)
    ->ArgNames({"city", "leg_m", "seeds", "ref", "guide"})
    ->Args({0, 5, 20, 1, 1})
    ->Args({0, 20, 20, 0, 1})
    ->Args({0, 40, 20, 0, 1})
    ->Args({1, 5, 20, 1, 1})
    ->Args({1, 20, 20, 0, 1})
    ->Args({1, 40, 20, 0, 1})
    ->Args({0, 5, 20, 1, 0})
    ->Args({0, 20, 20, 0, 0})
    ->Args({0, 40, 20, 0, 0})
    ->Args({1, 5, 20, 1, 0})
    ->Args({1, 20, 20, 0, 0})
    ->Args({1, 40, 20, 0, 0})
    ->Args({0, 20, 20, 1, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tensegrone
