// Roadmap build + guide-path search on generated worlds (docs/benchmarks.md "## Roadmap"): city and
// scale-N, one benchmark per seed so that medians over seeds can be taken from the JSON output.
//   bench_roadmap --benchmark_format=json | python3 scripts/... (see docs/benchmarks.md, ##
//   Roadmap)
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "tensegrone/generate/generate.hpp"
#include "tensegrone/planner/legs.hpp"
#include "tensegrone/roadmap/query.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace {

using namespace tensegrone;

struct Case {
  Scenario scenario;
  std::unique_ptr<world::World> world;
  roadmap::RoadmapQuery query;
};

const Case& caseOf(const std::string& family, std::uint64_t seed) {
  static std::map<std::pair<std::string, std::uint64_t>, Case> cache;
  auto it = cache.find({family, seed});
  if (it != cache.end()) return it->second;
  Case c;
  c.scenario = generate::generateScenario(family, seed).scenario;
  c.world = std::make_unique<world::World>(c.scenario.world);
  c.query = roadmap::queryOf(c.scenario, *c.world,
                             planner::bodyFigures(Tensegrity(c.scenario.robot.tensegrity),
                                                  c.scenario, c.scenario.start.face));
  return cache.emplace(std::make_pair(family, seed), std::move(c)).first->second;
}

void runFamily(benchmark::State& state, const std::string& family) {
  const auto seed = static_cast<std::uint64_t>(state.range(0));
  const Case& c = caseOf(family, seed);
  Roadmap r;
  for (auto _ : state) {
    Rng rng(c.scenario.planner.seed);
    r = roadmap::buildRoadmap(*c.world, c.query, c.scenario.planner.roadmap, rng, Termination{});
    benchmark::DoNotOptimize(r.nodes.data());
  }
  int guards = 0;
  for (const RoadmapNode& n : r.nodes) guards += n.kind == NodeKind::kGuard;
  state.counters["nodes"] = static_cast<double>(r.nodes.size());
  state.counters["guards"] = guards;
  state.counters["edges"] = static_cast<double>(r.edges.size());
  state.counters["paths"] = static_cast<double>(r.guide_paths.size());
  state.counters["solved"] = r.guide_paths.empty() ? 0 : 1;
  state.counters["draws"] = r.samples;
  state.counters["search_ms"] = r.search_ms;
  state.counters["obstacles"] = static_cast<double>(c.scenario.world.obstacles.size());
}

void BM_RoadmapCity(benchmark::State& s) { runFamily(s, "city"); }
void BM_RoadmapScale10(benchmark::State& s) { runFamily(s, "scale-10"); }
void BM_RoadmapScale100(benchmark::State& s) { runFamily(s, "scale-100"); }
void BM_RoadmapScale1000(benchmark::State& s) { runFamily(s, "scale-1000"); }

BENCHMARK(BM_RoadmapCity)->DenseRange(1, 20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoadmapScale10)->DenseRange(1, 10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoadmapScale100)->DenseRange(1, 10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoadmapScale1000)->DenseRange(1, 5)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
