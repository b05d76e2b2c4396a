// Rolling legs of 5, 20 and 40 m ending on a takeoff face, on forest- and city-like worlds built
// here (seeded), with the two-stage planner (SST + takeoff-face search), guided by a shortest grid
// path around the obstacles (as the joint planner passes the roadmap's guide) or unguided, and the
// exact reference search. Counters: success over solvable legs (an independent oracle decides the
// failed ones), CPU ms per leg (median, p95), rolls over the bound straight-line / (0.2934 L) (a
// lower bound of geodesic / (0.2934 L)) and over the reference search's rolls. rollingWitnessLegs:
// legs solvable by construction (bench::witnessLeg), success over all of them, rolls / witness.
//
// Environment: TENSEGRONE_BENCH_TIME_S = the planner's safety-net deadline (default 1 s wall);
// TENSEGRONE_BENCH_SETTINGS = "name=value;..." overrides RollingSettings fields (parameter sweeps);
// TENSEGRONE_BENCH_JUDGE=0 leaves failed legs unjudged (success then counts over all legs);
// TENSEGRONE_BENCH_REACH_S = the no-plan proof's deadline per failed leg (default 20 s wall);
// TENSEGRONE_BENCH_REF_EXPANSIONS = the cost reference's expansions (default 400000);
// TENSEGRONE_BENCH_REF_S = its wall-clock safety net per leg (default 30 s).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "peers/rolling_legs.hpp"
#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/rolling/geodesic.hpp"
#include "tensegrone/rolling/reachability.hpp"
#include "tensegrone/rolling/reference_search.hpp"
#include "tensegrone/rolling/roll_space.hpp"
#include "tensegrone/rolling/rolling_planner.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

/// The number in environment variable `name`, else `fallback`.
double envNumber(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atof(v) : fallback;
}

/// The planner's safety-net deadline, s wall.
double timeLimit() { return envNumber("TENSEGRONE_BENCH_TIME_S", 1.0); }
/// The no-plan proof's deadline on a failed leg, s wall.
double reachSeconds() { return envNumber("TENSEGRONE_BENCH_REACH_S", 20.0); }
/// The cost yardstick's safety net, s wall.
double refSeconds() { return envNumber("TENSEGRONE_BENCH_REF_S", 30.0); }
/// The cost yardstick's budget (default: its setting, 400000).
int refExpansions() {
  return static_cast<int>(
      envNumber("TENSEGRONE_BENCH_REF_EXPANSIONS", RollingSettings{}.reference_max_expansions));
}

/// TENSEGRONE_BENCH_JUDGE=0 skips the oracle on failed legs (quick parameter sweeps).
bool judge() {
  const char* v = std::getenv("TENSEGRONE_BENCH_JUDGE");
  return v == nullptr || std::string(v) != "0";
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
      if constexpr (std::is_same_v<T, RollingMethod>) {
        x = value == "reference" ? RollingMethod::kReference : RollingMethod::kSst;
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

/// Proof of unsolvability: the conservative flood fill (rolling::GeodesicField at the inner radius
/// + clearance, obstacles reaching the bounding radius) covers every valid centre position, so
/// when the start's cell does not reach the goal disc, no plan exists.
bool provablyEnclosed(const world::World& w, const Tensegrity& t, double clearance,
                      const Vec2& start, const Vec2& goal, double tolerance) {
  const rolling::GeodesicField cover(w, rolling::innerRadius(t) + clearance, t.boundingRadius(),
                                     0.1, goal, tolerance, rolling::innerRadius(t));
  return !cover.reaches(start);
}

/// A guide polyline: the shortest 8-connected path on a 0.2 m grid for a centre keeping the
/// bounding radius + clearance (else the inner radius + clearance), string-pulled.
std::vector<Vec3> guidePath(const world::World& w, const Tensegrity& t, double clearance,
                            const Vec2& start, const Vec2& goal, double z) {
  for (const double radius : {t.boundingRadius(), rolling::innerRadius(t)}) {
    const rolling::GeodesicField g(w, radius + clearance, t.boundingRadius(), 0.2, goal, 0.0,
                                   radius);
    const std::vector<Vec2> path = g.searchPath(start);
    if (path.empty() && !g.reaches(start)) continue;
    std::vector<Vec3> out;
    for (const Vec2& p : path) out.emplace_back(p.x(), p.y(), z);
    return out;  // interior points only: the planner adds the start and the goal
  }
  return {};
}

/// The bench's request for a leg: tolerance 0.5 m, ending on a takeoff face, guided or not.
rolling::RollRequest legRequest(const world::World& w, const Tensegrity& t,
                                const TensegritySpec& ts, const bench::RollingLeg& leg,
                                bool guided) {
  rolling::RollRequest req;
  req.start = leg.start;
  req.goal = leg.goal;
  req.tolerance = 0.5;
  req.final_faces = t.takeoffFaces(ts);
  if (guided)
    req.guide =
        guidePath(w, t, ts.clearance, leg.start.center.head<2>(), leg.goal, leg.start.center.z());
  return req;
}

/// Plans one leg with the two-stage planner under the safety-net deadline; `cpu_ms` = its CPU ms.
rolling::RollResult planLeg(const world::World& w, const Tensegrity& t, const TensegritySpec& ts,
                            const RollingSettings& settings, const rolling::RollRequest& req,
                            Rng& rng, double* cpu_ms) {
  const rolling::RollingPlanner planner(w, t, ts, settings);
  const double c0 = cpuMs();
  const rolling::RollResult r = planner.plan(req, rng, Termination::afterSeconds(timeLimit()));
  *cpu_ms = cpuMs() - c0;
  return r;
}

struct Row {
  std::vector<double> cpu_ms, over_bound, over_ref, ref_cpu_ms;
  int legs = 0, solved = 0, enclosed = 0, reach_unsolved = 0, ref_unsolved = 0, undecided = 0,
      ref_solved = 0;
};

/// Decides a failed leg: proven enclosed (flood fill), else proven unreachable by the resting
/// centres' over-approximation (rolling::proveNoPlan, 0.05 m x 2 deg cells,
/// TENSEGRONE_BENCH_REACH_S wall seconds, default 20), else the reference search with a large
/// budget (a path = solvable; every state expanded = unsolvable at its resolution; else undecided,
/// counted as solvable).
void judgeFailure(const WorldSpec& spec, const world::World& w, const Tensegrity& t,
                  const TensegritySpec& ts, const rolling::RollRequest& req, Row* row) {
  if (provablyEnclosed(w, t, ts.clearance, req.start.center.head<2>(), req.goal, req.tolerance)) {
    ++row->enclosed;
    return;
  }
  const double travel = rolling::maxRollTravel(PrimitiveLibrary::fromSpec(t, ts), t);
  const double c0 = cpuMs();
  const rolling::ReachResult reach =
      rolling::proveNoPlan(spec, t, ts.clearance, travel, req.start.center.head<2>(), req.goal,
                           req.tolerance, {}, Termination::afterSeconds(reachSeconds()));
  if (std::getenv("TENSEGRONE_BENCH_VERBOSE") != nullptr)
    std::fprintf(stderr, "  reach: no_plan %d connected %d cells %ld tested %ld dead %ld %.0f ms\n",
                 reach.no_plan, reach.connected, reach.cells, reach.tested, reach.dead,
                 cpuMs() - c0);
  if (reach.no_plan) {
    ++row->reach_unsolved;
    return;
  }
  RollingSettings rs;
  rs.planner = RollingMethod::kReference;
  rs.reference_max_expansions = 600000;
  const rolling::RollingPlanner reference(w, t, ts, rs);
  Rng rng(1);
  const rolling::RollResult ref = reference.plan(req, rng, Termination::afterSeconds(60.0));
  if (!ref.ok() && ref.reason == "goal enclosed") {
    ++row->ref_unsolved;
  } else if (!ref.ok()) {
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
    int fail_stage1 = 0, fail_stage2 = 0, fail_time = 0, fallback_used = 0, fallback_solved = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const WorldSpec spec = bench::rollingWorld(city, static_cast<std::uint64_t>(seed));
      const world::World w(spec);
      bench::RollingLeg leg;
      if (!bench::rollingLeg(w, t, d, static_cast<std::uint64_t>(seed), &leg)) continue;
      ++row.legs;
      const rolling::RollRequest req = legRequest(w, t, ts, leg, guided);
      Rng rng(static_cast<std::uint64_t>(seed));
      double ms = 0.0;
      const rolling::RollResult r = planLeg(w, t, ts, settings, req, rng, &ms);
      row.cpu_ms.push_back(ms);
      if (std::getenv("TENSEGRONE_BENCH_VERBOSE") != nullptr)
        std::fprintf(stderr,
                     "seed %d status %s reason '%s' cpu %.1f ms s1 %d s2 %d exp %ld fb %d\n", seed,
                     io::toText(r.status), r.reason.c_str(), row.cpu_ms.back(), r.stage1_iterations,
                     r.stage2_iterations, r.reference_expansions, r.fallback_used);
      fallback_used += r.fallback_used;
      fallback_solved += r.fallback_used && r.ok();
      if (!r.ok()) {
        ++(r.status == PlannerStatus::kTimeout ? fail_time
           : r.reason == "goal enclosed"       ? fail_stage1
                                               : fail_stage2);
        if (judge()) judgeFailure(spec, w, t, ts, req, &row);
        continue;
      }
      ++row.solved;
      row.over_bound.push_back(r.rolls / ((d - req.tolerance) / (0.2934 * t.rodLength())));
      if (!with_reference) continue;
      RollingSettings rs;
      rs.planner = RollingMethod::kReference;
      rs.reference_max_expansions = refExpansions();
      const rolling::RollingPlanner reference(w, t, ts, rs);
      const double c1 = cpuMs();
      const rolling::RollResult ref =
          reference.plan(req, rng, Termination::afterSeconds(refSeconds()));
      row.ref_cpu_ms.push_back(cpuMs() - c1);
      if (!ref.ok()) continue;
      ++row.ref_solved;
      row.over_ref.push_back(static_cast<double>(r.rolls) / ref.rolls);
    }
    const int unsolvable = row.enclosed + row.reach_unsolved + row.ref_unsolved;
    const int solvable = row.legs - unsolvable;
    state.counters["legs"] = row.legs;
    state.counters["unsolvable"] = unsolvable;
    state.counters["unsolvable_floodfill"] = row.enclosed;
    state.counters["unsolvable_reach"] = row.reach_unsolved;
    state.counters["undecided"] = row.undecided;
    state.counters["fail_stage1"] = fail_stage1;
    state.counters["fail_stage2"] = fail_stage2;
    state.counters["fail_time"] = fail_time;
    state.counters["fallback_used"] = fallback_used;
    state.counters["fallback_solved"] = fallback_solved;
    state.counters["success_pct"] = solvable > 0 ? 100.0 * row.solved / solvable : 0.0;
    state.counters["cpu_median_ms"] = percentile(row.cpu_ms, 0.5);
    state.counters["cpu_p95_ms"] = percentile(row.cpu_ms, 0.95);
    state.counters["rolls_over_bound_median"] = percentile(row.over_bound, 0.5);
    state.counters["rolls_over_bound_p95"] = percentile(row.over_bound, 0.95);
    state.counters["rolls_over_bound_max"] = percentile(row.over_bound, 1.0);  // the worst leg
    state.counters["cpu_max_ms"] = percentile(row.cpu_ms, 1.0);
    if (with_reference) {
      state.counters["ref_solved"] = row.ref_solved;
      state.counters["ref_cpu_median_ms"] = percentile(row.ref_cpu_ms, 0.5);
      state.counters["rolls_over_ref_median"] = percentile(row.over_ref, 0.5);
      state.counters["rolls_over_ref_max"] = percentile(row.over_ref, 1.0);
    }
  }
}

/// Legs solvable by construction (bench::witnessLeg): success over all of them, no oracle; rolls
/// over the witness walk's rolls (an upper bound on the optimum: below 1 = cheaper than the walk).
/// A walk that does not reach its target within its roll cap ends where it is (a shorter leg).
void rollingWitnessLegs(benchmark::State& state) {
  const bool city = state.range(0) == 1;
  const double d = static_cast<double>(state.range(1));
  const int seeds = static_cast<int>(state.range(2));
  const bool guided = state.range(3) == 1;
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  const RollingSettings settings = benchSettings();
  const PrimitiveLibrary lib = PrimitiveLibrary::fromSpec(t, ts);
  std::vector<int> faces;
  for (const FaceNodes& f : t.takeoffFaces(ts)) faces.push_back(t.faceIndex(f));
  std::sort(faces.begin(), faces.end());
  for (auto _ : state) {
    std::vector<double> cpu_ms, over_witness, walk_rolls, span_m;
    int legs = 0, solved = 0, reached = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const world::World w(bench::rollingWorld(city, static_cast<std::uint64_t>(seed)));
      const rolling::RollingCollision collision(w, t, kGround, ts.clearance);
      const rolling::RollSpace space(t, lib, collision);
      bench::RollingLeg leg, drawn;
      bench::rollingLeg(w, t, d, static_cast<std::uint64_t>(seed), &drawn);
      std::vector<PlanarState> walk;
      if (!bench::witnessLeg(w, space, faces, ts.clearance, d, static_cast<std::uint64_t>(seed),
                             &leg, &walk))
        continue;
      ++legs;
      const double miss = (leg.goal - drawn.goal).norm();
      reached += miss <= 1.0;
      const int witness_rolls = static_cast<int>(walk.size()) - 1;
      walk_rolls.push_back(witness_rolls);
      span_m.push_back((leg.goal - leg.start.center.head<2>()).norm());
      const rolling::RollRequest req = legRequest(w, t, ts, leg, guided);
      Rng rng(static_cast<std::uint64_t>(seed));
      double ms = 0.0;
      const rolling::RollResult r = planLeg(w, t, ts, settings, req, rng, &ms);
      cpu_ms.push_back(ms);
      if (std::getenv("TENSEGRONE_BENCH_VERBOSE") != nullptr)
        std::fprintf(stderr,
                     "seed %d status %s reason '%s' cpu %.1f ms rolls %d witness %d miss %.1f m\n",
                     seed, io::toText(r.status), r.reason.c_str(), cpu_ms.back(), r.rolls,
                     witness_rolls, miss);
      if (!r.ok()) continue;
      ++solved;
      over_witness.push_back(static_cast<double>(r.rolls) / std::max(1, witness_rolls));
    }
    state.counters["legs"] = legs;
    state.counters["solved"] = solved;
    state.counters["walk_reached_target"] = reached;  // the walk ended within 1 m of its target
    state.counters["success_pct"] = legs > 0 ? 100.0 * solved / legs : 0.0;
    state.counters["cpu_median_ms"] = percentile(cpu_ms, 0.5);
    state.counters["cpu_p95_ms"] = percentile(cpu_ms, 0.95);
    state.counters["cpu_max_ms"] = percentile(cpu_ms, 1.0);
    state.counters["rolls_over_witness_median"] = percentile(over_witness, 0.5);
    state.counters["rolls_over_witness_max"] = percentile(over_witness, 1.0);
    state.counters["witness_rolls_median"] = percentile(walk_rolls, 0.5);
    state.counters["start_goal_m_median"] = percentile(span_m, 0.5);
  }
}

// Args: city?, leg length m, seeds, guided?
BENCHMARK(rollingWitnessLegs)
    ->ArgNames({"city", "leg_m", "seeds", "guide"})
    ->ArgsProduct({{0, 1}, {5, 20, 40}, {20}, {1, 0}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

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
    ->Args({0, 40, 10, 1, 1})  // the reference on 40 m legs (set TENSEGRONE_BENCH_REF_*)
    ->Args({1, 20, 20, 1, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tensegrone
