// Rolling legs of 5, 20 and 40 m ending on a takeoff face, on forest- and city-like worlds built
// here (seeded), with the two-stage planner (SST + takeoff-face search) and the exact reference
// search. Counters: success %, median and p95 time, rolls over the bound straight-line / (0.2934 L)
// (a lower bound of geodesic / (0.2934 L)) and over the reference search's rolls.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "tensegrone/rolling/rolling_planner.hpp"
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

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1,
                    static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
}

void rollingLegs(benchmark::State& state) {
  const bool city = state.range(0) == 1;
  const double d = static_cast<double>(state.range(1));
  const int seeds = static_cast<int>(state.range(2));
  const bool with_reference = state.range(3) == 1;
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec ts;
  for (auto _ : state) {
    std::vector<double> ms, over_bound, over_ref, ref_ms;
    int solved = 0, legs = 0, ref_solved = 0, fail_stage1 = 0, fail_stage2 = 0, fail_time = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const world::World w(makeWorld(city, static_cast<std::uint64_t>(seed)));
      Rng leg_rng(static_cast<std::uint64_t>(seed), 5);
      Leg leg;
      if (!makeLeg(w, t, d, leg_rng, &leg)) continue;
      ++legs;
      rolling::RollRequest req;
      req.start = leg.start;
      req.goal = leg.goal;
      req.tolerance = 0.5;
      req.final_faces = t.takeoffFaces(ts);
      const rolling::RollingPlanner planner(w, t, ts, RollingSettings());
      Rng rng(static_cast<std::uint64_t>(seed));
      const auto t0 = std::chrono::steady_clock::now();
      const rolling::RollResult r = planner.plan(req, rng, Termination::afterSeconds(timeLimit()));
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (!r.ok) {
        ++(r.reason == "goal enclosed" ? fail_stage1
           : r.reason == "time limit"  ? fail_time
                                       : fail_stage2);
        continue;
      }
      ++solved;
      over_bound.push_back(r.rolls / ((d - req.tolerance) / (0.2934 * t.rodLength())));
      if (!with_reference) continue;
      RollingSettings rs;
      rs.planner = "reference";
      const rolling::RollingPlanner reference(w, t, ts, rs);
      const auto t1 = std::chrono::steady_clock::now();
      const rolling::RollResult ref = reference.plan(req, rng, Termination::afterSeconds(30.0));
      ref_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count());
      if (!ref.ok) continue;
      ++ref_solved;
      over_ref.push_back(static_cast<double>(r.rolls) / ref.rolls);
    }
    state.counters["legs"] = legs;
    state.counters["fail_stage1"] = fail_stage1;
    state.counters["fail_stage2"] = fail_stage2;
    state.counters["fail_time"] = fail_time;
    state.counters["success_pct"] = legs > 0 ? 100.0 * solved / legs : 0.0;
    state.counters["median_ms"] = percentile(ms, 0.5);
    state.counters["p95_ms"] = percentile(ms, 0.95);
    state.counters["rolls_over_bound_median"] = percentile(over_bound, 0.5);
    state.counters["rolls_over_bound_p95"] = percentile(over_bound, 0.95);
    if (with_reference) {
      state.counters["ref_solved"] = ref_solved;
      state.counters["ref_median_ms"] = percentile(ref_ms, 0.5);
      state.counters["rolls_over_ref_median"] = percentile(over_ref, 0.5);
      state.counters["rolls_over_ref_max"] = percentile(over_ref, 1.0);
    }
  }
}

// Args: city?, leg length m, seeds, with reference?
BENCHMARK(rollingLegs)
    ->ArgNames({"city", "leg_m", "seeds", "ref"})
    ->Args({0, 5, 20, 1})
    ->Args({0, 20, 20, 0})
    ->Args({0, 20, 20, 1})
    ->Args({0, 40, 20, 0})
    ->Args({1, 5, 20, 1})
    ->Args({1, 20, 20, 0})
    ->Args({1, 40, 20, 0})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tensegrone
