// World query cost against world size at equal obstacle density (docs/benchmarks.md "## World":
// the 1000-obstacle world must cost at most 3x the 10-obstacle one). City density: 30 obstacles on
// 40 x 40 m.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tensegrone/core/random.hpp"
#include "tensegrone/world/world.hpp"

namespace {

using tensegrone::Obstacle;
using tensegrone::Rng;
using tensegrone::ShapeType;
using tensegrone::Vec2;
using tensegrone::Vec3;
using tensegrone::WorldSpec;

constexpr double kAreaPerObstacle = 40.0 * 40.0 / 30.0;

/// Boxes with yaw, cylinders and prisms 1-8 m wide, 0.5-6 m tall, as in the city suite.
WorldSpec cityLike(int n, std::uint64_t seed) {
  Rng rng(seed);
  const double side = std::sqrt(kAreaPerObstacle * n);
  WorldSpec spec;
  spec.bounds.max = Vec3(side, side, 8.0);
  for (int k = 0; k < n; ++k) {
    Obstacle o;
    const Vec2 c(rng.uniform(0, side), rng.uniform(0, side));
    const double w = rng.uniform(1, 8), h = rng.uniform(0.5, 6);
    o.top_rollable = true;
    if (k % 3 == 0) {
      o.type = ShapeType::kBox;
      o.center = Vec3(c.x(), c.y(), 0.5 * h);
      o.size = Vec3(w, rng.uniform(1, 8), h);
      o.yaw_deg = rng.uniform(-90, 90);
    } else if (k % 3 == 1) {
      o.type = ShapeType::kCylinder;
      o.center = Vec3(c.x(), c.y(), 0.0);
      o.radius = 0.5 * w;
      o.z_max = h;
    } else {
      o.type = ShapeType::kPrism;
      for (int i = 0; i < 6; ++i) {
        const double a = 2.0 * tensegrone::kPi * i / 6.0;
        o.polygon.push_back(c + 0.5 * w * Vec2(std::cos(a), std::sin(a)));
      }
      o.z_max = h;
    }
    spec.obstacles.push_back(o);
  }
  return spec;
}

std::vector<Vec3> queryPoints(const WorldSpec& spec, int count) {
  Rng rng(99);
  std::vector<Vec3> pts;
  for (int i = 0; i < count; ++i) {
    pts.emplace_back(rng.uniform(0, spec.bounds.max.x()), rng.uniform(0, spec.bounds.max.y()),
                     rng.uniform(0, 8));
  }
  return pts;
}

void BM_SignedDistance(benchmark::State& state) {
  const WorldSpec spec = cityLike(static_cast<int>(state.range(0)), 1);
  const tensegrone::world::World world(spec);
  const std::vector<Vec3> pts = queryPoints(spec, 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.signedDistance(pts[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SignedDistance)->Arg(10)->Arg(100)->Arg(1000);

/// Points along a random walk (0.5 m steps) through the world, as a planner queries: spatially
/// coherent, so the cost measures the search rather than cache misses of random access.
std::vector<Vec3> walkPoints(const WorldSpec& spec, int count) {
  Rng rng(98);
  std::vector<Vec3> pts{Vec3(0.5 * spec.bounds.max.x(), 0.5 * spec.bounds.max.y(), 3.0)};
  while (static_cast<int>(pts.size()) < count) {
    const double a = rng.uniform(0, 2 * tensegrone::kPi);
    Vec3 p = pts.back() + 0.5 * Vec3(std::cos(a), std::sin(a), rng.uniform(-0.5, 0.5));
    p = p.cwiseMax(spec.bounds.min).cwiseMin(spec.bounds.max);
    pts.push_back(p);
  }
  return pts;
}

void BM_SignedDistanceWalk(benchmark::State& state) {
  const WorldSpec spec = cityLike(static_cast<int>(state.range(0)), 1);
  const tensegrone::world::World world(spec);
  const std::vector<Vec3> pts = walkPoints(spec, 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.signedDistance(pts[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SignedDistanceWalk)->Arg(10)->Arg(100)->Arg(1000);

/// The sphere tracing World::segmentClear did before its exact test (kept here as the reference
/// of the "old" rows): steps of the exact distance minus the clearance, at least 1e-4 m.
bool tracedSegmentClear(const tensegrone::world::World& world, const Vec3& a, const Vec3& b,
                        double clearance) {
  const double length = (b - a).norm();
  const Vec3 dir = length > 0.0 ? Vec3((b - a) / length) : Vec3::Zero();
  for (double t = 0.0;;) {
    const double d = world.signedDistanceUpTo(a + t * dir, clearance + (length - t));
    if (d < clearance) return false;
    if (d >= clearance + (length - t) || t >= length) return true;
    t = std::min(length, t + std::max(d - clearance, 1e-4));
  }
}

/// Segments of range(1) m in random horizontal directions with the aerial clearance (0.2 m),
/// tested exactly (range(2) = 0) or by the old sphere tracing (1).
void BM_SegmentClear(benchmark::State& state) {
  const WorldSpec spec = cityLike(static_cast<int>(state.range(0)), 1);
  const tensegrone::world::World world(spec);
  const std::vector<Vec3> pts = queryPoints(spec, 4096);
  const double length = static_cast<double>(state.range(1));
  const bool traced = state.range(2) == 1;
  Rng rng(7);
  std::vector<Vec3> ends;
  for (const Vec3& p : pts) {
    const double a = rng.uniform(0, 2 * tensegrone::kPi);
    ends.push_back(p + length * Vec3(std::cos(a), std::sin(a), 0.0));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 4095;
    benchmark::DoNotOptimize(traced ? tracedSegmentClear(world, pts[k], ends[k], 0.2)
                                    : world.segmentClear(pts[k], ends[k], 0.2));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SegmentClear)->ArgsProduct({{10, 100, 1000}, {2, 12}, {0, 1}});

void BM_BuildWorld(benchmark::State& state) {
  const WorldSpec spec = cityLike(static_cast<int>(state.range(0)), 1);
  for (auto _ : state) {
    tensegrone::world::World world(spec);
    benchmark::DoNotOptimize(world.surfaces().size());
  }
}
BENCHMARK(BM_BuildWorld)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
