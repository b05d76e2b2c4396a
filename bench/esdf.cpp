// ESDF build rate on a 100 x 100 x 40 voxel city-like region (target >= 30 M voxels/s, one core).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "tensegrone/core/random.hpp"
#include "tensegrone/world/esdf.hpp"
#include "tensegrone/world/world.hpp"

namespace {

using tensegrone::Aabb;
using tensegrone::Obstacle;
using tensegrone::Rng;
using tensegrone::ShapeType;
using tensegrone::Vec3;

/// 20 x 20 x 8 m at 0.2 m: boxes 1-8 m wide, 0.5-6 m tall, at the city's density (30 on 40 x 40 m).
tensegrone::WorldSpec cityBlock(std::uint64_t seed) {
  Rng rng(seed);
  tensegrone::WorldSpec spec;
  spec.bounds.max = Vec3(20, 20, 8);
  for (int k = 0; k < 8; ++k) {
    Obstacle o;
    o.type = k % 4 == 3 ? ShapeType::kCylinder : ShapeType::kBox;
    const double h = rng.uniform(0.5, 6);
    o.center = Vec3(rng.uniform(0, 20), rng.uniform(0, 20), 0.5 * h);
    o.size = Vec3(rng.uniform(1, 8), rng.uniform(1, 8), h);
    o.yaw_deg = rng.uniform(-90, 90);
    o.radius = 0.25 * o.size.x();
    o.z_max = h;
    spec.obstacles.push_back(o);
  }
  return spec;
}

Aabb region() {
  Aabb r;
  r.max = Vec3(20, 20, 8);
  return r;
}

void BM_EsdfBuild(benchmark::State& state) {
  const tensegrone::world::World world(cityBlock(static_cast<std::uint64_t>(state.range(0))));
  std::size_t voxels = 0;
  for (auto _ : state) {
    const tensegrone::world::Esdf esdf(world, region(), 0.2);
    voxels += esdf.voxelCount();
    benchmark::DoNotOptimize(esdf.voxelDistance({50, 50, 20}));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(voxels));
}
BENCHMARK(BM_EsdfBuild)->DenseRange(1, 5)->Unit(benchmark::kMillisecond);

void BM_EsdfTransformOnly(benchmark::State& state) {
  const tensegrone::world::World world(cityBlock(static_cast<std::uint64_t>(state.range(0))));
  const tensegrone::world::Esdf rasterized(world, region(), 0.2);
  std::vector<std::uint8_t> occ(rasterized.voxelCount());
  const Eigen::Vector3i d = rasterized.dims();
  for (int k = 0; k < d.z(); ++k)
    for (int j = 0; j < d.y(); ++j)
      for (int i = 0; i < d.x(); ++i)
        occ[rasterized.index(i, j, k)] = rasterized.occupied({i, j, k});
  std::size_t voxels = 0;
  for (auto _ : state) {
    const auto esdf = tensegrone::world::Esdf::fromOccupancy(Vec3::Zero(), 0.2, d, occ);
    voxels += esdf.voxelCount();
    benchmark::DoNotOptimize(esdf.voxelDistance({50, 50, 20}));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(voxels));
}
BENCHMARK(BM_EsdfTransformOnly)->DenseRange(1, 5)->Unit(benchmark::kMillisecond);

}  // namespace
