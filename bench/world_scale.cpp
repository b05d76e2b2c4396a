// World construction against the obstacle count N on the generated suites at city density
// (scale-10 ... scale-10000, site: docs/suites.md), stage by stage as World's constructor runs
// them: preparing the obstacles, the spatial index, labelling the rollable surfaces, and the
// whole constructor. docs/benchmarks.md, "Kilometre worlds", fits the log-log slope.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "tensegrone/generate/generate.hpp"
#include "tensegrone/world/detail/world_impl.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace {

using namespace tensegrone;
using world::detail::WorldState;

const char* const kFamilies[] = {"scale-10", "scale-100", "scale-1000", "scale-10000", "site"};

const WorldSpec& specOf(int family) {
  static std::map<int, WorldSpec> cache;
  auto it = cache.find(family);
  if (it == cache.end())
    it = cache.emplace(family, generate::generateScenario(kFamilies[family], 1).scenario.world)
             .first;
  return it->second;
}

/// What World's constructor does before the index: per-obstacle boxes, rotations, prepared shapes.
WorldState prepared(const WorldSpec& spec, std::vector<Aabb>* boxes) {
  WorldState w;
  w.spec = spec;
  for (const Obstacle& o : w.spec.obstacles) {
    boxes->push_back(world::boundingBox(o));
    w.rotation.push_back(world::detail::Rotation2::of(o));
    w.prepared.emplace_back(o);
  }
  return w;
}

/// The index's extent: the bounds grown over every box (as World's constructor does).
Aabb extentOf(const WorldSpec& spec, const std::vector<Aabb>& boxes) {
  Aabb e = spec.bounds;
  for (const Aabb& b : boxes) {
    e.min = e.min.cwiseMin(b.min);
    e.max = e.max.cwiseMax(b.max);
  }
  return e;
}

void label(benchmark::State& state, int family) {
  const WorldSpec& spec = specOf(family);
  state.SetLabel(kFamilies[family]);
  state.counters["N"] = static_cast<double>(spec.obstacles.size());
}

void BM_Prepare(benchmark::State& state) {
  const int f = static_cast<int>(state.range(0));
  label(state, f);
  for (auto _ : state) {
    std::vector<Aabb> boxes;
    WorldState w = prepared(specOf(f), &boxes);
    benchmark::DoNotOptimize(w.prepared.data());
  }
}

void BM_SpatialIndex(benchmark::State& state) {
  const int f = static_cast<int>(state.range(0));
  label(state, f);
  std::vector<Aabb> boxes;
  (void)prepared(specOf(f), &boxes);
  const Aabb extent = extentOf(specOf(f), boxes);
  for (auto _ : state) {
    world::detail::SpatialIndex index(boxes, extent);
    benchmark::DoNotOptimize(index.nx());
  }
}

void BM_LabelSurfaces(benchmark::State& state) {
  const int f = static_cast<int>(state.range(0));
  label(state, f);
  std::vector<Aabb> boxes;
  WorldState base = prepared(specOf(f), &boxes);
  base.index = world::detail::SpatialIndex(boxes, extentOf(specOf(f), boxes));
  for (auto _ : state) {
    state.PauseTiming();
    WorldState w = base;
    state.ResumeTiming();
    world::detail::labelSurfaces(w);
    benchmark::DoNotOptimize(w.surfaces.data());
  }
}

void BM_World(benchmark::State& state) {
  const int f = static_cast<int>(state.range(0));
  label(state, f);
  for (auto _ : state) {
    world::World w(specOf(f));
    benchmark::DoNotOptimize(w.surfaces().size());
  }
}

#define FAMILIES DenseRange(0, 4)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_Prepare)->FAMILIES;
BENCHMARK(BM_SpatialIndex)->FAMILIES;
BENCHMARK(BM_LabelSurfaces)->FAMILIES;
BENCHMARK(BM_World)->FAMILIES;

}  // namespace
