// Aerial legs (paper Sec. 4.1): ESDF, A*, pruning and optimization times for 10, 20 and 40 m legs
// in city worlds, medians over seeds. Run: build/bin/bench_aerial --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "peers/aerial_legs.hpp"

namespace tensegrone::bench {
namespace {

constexpr int kSeeds = 21;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct LegCase {
  world::World world;
  aerial::AerialRequest request;
};

std::vector<LegCase> makeCases(double length) {
  std::vector<LegCase> cases;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed), 5);
    world::World w(cityWorld(rng));
    aerial::AerialRequest req;
    if (cityLeg(rng, w, length, req)) cases.push_back({std::move(w), req});
  }
  return cases;
}

/// Each benchmark iteration plans every seed's leg once; the counters are medians over seeds.
void BM_AerialLeg(benchmark::State& state, CollisionMethod collision) {
  const double length = static_cast<double>(state.range(0));
  const std::vector<LegCase> cases = makeCases(length);
  AerialSettings settings;
  settings.collision = collision;
  std::vector<double> esdf, astar, prune, opt, total, cpu_total, wall_total, len;
  int solved = 0, runs = 0;
  for (auto _ : state) {
    for (const LegCase& c : cases) {
      const aerial::AerialResult r =
          aerial::planFlight(c.world, c.request, kAerialRobot, settings, Termination());
      esdf.push_back(r.esdf_cpu_ms);
      astar.push_back(r.astar_cpu_ms);
      prune.push_back(r.prune_cpu_ms);
      opt.push_back(r.optimize_cpu_ms);
      total.push_back(r.astar_cpu_ms + r.prune_cpu_ms + r.optimize_cpu_ms);
      cpu_total.push_back(r.esdf_cpu_ms + r.astar_cpu_ms + r.prune_cpu_ms + r.optimize_cpu_ms);
      wall_total.push_back(r.esdf_ms + r.astar_ms + r.prune_ms + r.optimize_ms);
      if (r.ok()) len.push_back(r.length_m / length);
      solved += r.ok();
      ++runs;
    }
  }
  // Medians over seeds of this thread's CPU time per stage (the machine is shared: wall time is
  // reported too, but preemption inflates it).
  state.counters["legs"] = static_cast<double>(cases.size());
  state.counters["solved_pct"] = runs ? 100.0 * solved / runs : 0.0;
  state.counters["esdf_ms"] = median(esdf);
  state.counters["astar_ms"] = median(astar);
  state.counters["prune_ms"] = median(prune);
  state.counters["optimize_ms"] = median(opt);
  state.counters["leg_ms"] = median(total);  // A* + pruning + optimization
  state.counters["with_esdf_ms"] = median(cpu_total);
  state.counters["wall_with_esdf_ms"] = median(wall_total);
  state.counters["length_ratio"] = median(len);  // flown arc length / straight-line distance
}

void legLengths(benchmark::internal::Benchmark* b) {
  b->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->Iterations(3);
}
BENCHMARK_CAPTURE(BM_AerialLeg, esdf, CollisionMethod::kEsdf)->Apply(legLengths);
BENCHMARK_CAPTURE(BM_AerialLeg, guided, CollisionMethod::kGuided)->Apply(legLengths);

}  // namespace
}  // namespace tensegrone::bench
