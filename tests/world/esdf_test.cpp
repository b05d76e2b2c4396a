// The ESDF against brute force over every voxel pair, and its gradient against finite differences.
#include "tensegrone/world/esdf.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

/// Signed distance by the definition: to the nearest centre of the other kind (occupied for a free
/// voxel, free for an occupied one, negative then).
double bruteSigned(const Esdf& e, const Eigen::Vector3i& v) {
  const bool occ = e.occupied(v);
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector3i d = e.dims();
  for (int k = 0; k < d.z(); ++k)
    for (int j = 0; j < d.y(); ++j)
      for (int i = 0; i < d.x(); ++i) {
        const Eigen::Vector3i w(i, j, k);
        if (e.occupied(w) != occ) best = std::min(best, (w - v).cast<double>().norm());
      }
  return (occ ? -best : best) * e.resolution();
}

std::vector<std::uint8_t> randomOccupancy(Rng& rng, const Eigen::Vector3i& dims, double p) {
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(dims.prod()));
  for (auto& o : occ) o = rng.uniform01() < p ? 1 : 0;
  return occ;
}

void expectMatchesBruteForce(const Esdf& e) {
  const Eigen::Vector3i d = e.dims();
  for (int k = 0; k < d.z(); ++k)
    for (int j = 0; j < d.y(); ++j)
      for (int i = 0; i < d.x(); ++i) {
        const Eigen::Vector3i v(i, j, k);
        const double b = bruteSigned(e, v);
        if (std::isinf(b)) {
          EXPECT_EQ(e.voxelDistance(v), b);
        } else {
          EXPECT_NEAR(e.voxelDistance(v), b, 1e-6 * std::max(1.0, std::abs(b))) << v.transpose();
        }
      }
}

TEST(Esdf, RandomGridsMatchBruteForce) {
  Rng rng(3);
  for (int t = 0; t < 12; ++t) {
    const Eigen::Vector3i dims(1 + static_cast<int>(rng.uniformInt(12)),
                               1 + static_cast<int>(rng.uniformInt(12)),
                               1 + static_cast<int>(rng.uniformInt(9)));
    const double p = std::pow(10.0, rng.uniform(-2.0, -0.1));  // sparse to dense
    const Esdf e = Esdf::fromOccupancy(Vec3(1, -2, 0.5), 0.25, dims, randomOccupancy(rng, dims, p));
    expectMatchesBruteForce(e);
  }
}

TEST(Esdf, AllFreeAndAllOccupied) {
  const Eigen::Vector3i dims(4, 3, 2);
  const Esdf free = Esdf::fromOccupancy(Vec3::Zero(), 0.5, dims, std::vector<std::uint8_t>(24, 0));
  const Esdf full = Esdf::fromOccupancy(Vec3::Zero(), 0.5, dims, std::vector<std::uint8_t>(24, 1));
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(free.voxelDistance({i, 1, 1}), std::numeric_limits<float>::infinity());
    EXPECT_EQ(full.voxelDistance({i, 2, 0}), -std::numeric_limits<float>::infinity());
  }
  Vec3 g;
  EXPECT_TRUE(std::isinf(free.distance(Vec3(1, 1, 0.5), &g)));
  EXPECT_EQ(g, Vec3::Zero());
  std::vector<std::uint8_t> one(24, 0);
  one[free.index(3, 2, 1)] = 1;  // a single occupied corner voxel
  const Esdf corner = Esdf::fromOccupancy(Vec3::Zero(), 0.5, dims, one);
  expectMatchesBruteForce(corner);
  EXPECT_NEAR(corner.voxelDistance({0, 0, 0}), 0.5 * std::sqrt(9.0 + 4.0 + 1.0), 1e-6);
  EXPECT_NEAR(corner.voxelDistance({3, 2, 1}), -0.5, 1e-6);
}

TEST(Esdf, RasterizesTheExactShapes) {
  const WorldSpec spec = testing::randomWorld(5, 12, 8.0);
  const World w(spec);
  Aabb region;
  region.min = Vec3(-0.5, -0.5, 0.0);
  region.max = Vec3(8.5, 8.5, 4.0);
  const Esdf e(w, region, 0.25);
  EXPECT_EQ(e.dims(), Eigen::Vector3i(36, 36, 16));
  int occupied = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 36; ++j)
      for (int i = 0; i < 36; ++i) {
        const Eigen::Vector3i v(i, j, k);
        const bool inside = w.signedDistance(e.centerOf(v)) < 0.0;
        EXPECT_EQ(e.occupied(v), inside) << v.transpose();
        occupied += inside;
      }
  EXPECT_GT(occupied, 100);
  // Spot-check distances by brute force on a subsample.
  for (int s = 0; s < 40; ++s) {
    const Eigen::Vector3i v((s * 7) % 36, (s * 13) % 36, (s * 5) % 16);
    EXPECT_NEAR(e.voxelDistance(v), bruteSigned(e, v), 1e-5);
  }
  EXPECT_EQ(e.voxelOf(e.centerOf({3, 4, 5})), Eigen::Vector3i(3, 4, 5));
}

TEST(Esdf, InterpolationAndGradient) {
  Rng rng(9);
  const Eigen::Vector3i dims(10, 9, 8);
  const Esdf e = Esdf::fromOccupancy(Vec3(0, 0, 0), 0.2, dims, randomOccupancy(rng, dims, 0.05));
  // At a voxel centre the interpolation gives the voxel's value.
  EXPECT_NEAR(e.distance(e.centerOf({4, 5, 6})), e.voxelDistance({4, 5, 6}), 1e-6);
  int checked = 0;
  for (int t = 0; t < 200; ++t) {
    const Vec3 p(rng.uniform(0.15, 1.85), rng.uniform(0.15, 1.65), rng.uniform(0.15, 1.45));
    // Finite differences are valid away from the cell faces, where the gradient is discontinuous.
    const Vec3 frac = (p / 0.2).array() - 0.5 - ((p / 0.2).array() - 0.5).floor();
    if ((frac.array() < 0.01).any() || (frac.array() > 0.99).any()) continue;
    Vec3 g;
    const double d = e.distance(p, &g);
    const double h = 1e-5;
    for (int a = 0; a < 3; ++a) {
      Vec3 dp = Vec3::Zero();
      dp[a] = h;
      const double fd = (e.distance(p + dp) - e.distance(p - dp)) / (2 * h);
      EXPECT_NEAR(g[a], fd, 1e-6) << p.transpose();
    }
    EXPECT_TRUE(std::isfinite(d));
    ++checked;
  }
  EXPECT_GT(checked, 100);
  // Outside the grid the value is clamped: no change along the clamped axis.
  Vec3 g;
  e.distance(Vec3(-1.0, 1.0, 1.0), &g);
  EXPECT_EQ(g.x(), 0.0);
}

/// A clock that moves 1 ms forward each time it is read (counted in *reads): the Termination
/// expires at the given read.
Termination expiresAtRead(int read, const std::shared_ptr<int>& reads) {
  const auto t0 = Termination::Clock::time_point{};
  return Termination(t0 + std::chrono::milliseconds(read),
                     [t0, reads] { return t0 + std::chrono::milliseconds(++*reads); });
}

TEST(Esdf, ADeadlineStopsTheBuildAndSaysSo) {
  const World w(testing::randomWorld(5, 12, 8.0));
  const Aabb region{Vec3(0, 0, 0), Vec3(8, 8, 3)};
  const Esdf full(w, region, 0.25);
  EXPECT_TRUE(full.complete());
  // How often a whole build polls: once per obstacle, then once per slab of each pass.
  auto reads = std::make_shared<int>(0);
  const Esdf late(w, region, 0.25, expiresAtRead(1 << 30, reads));
  const int polls = *reads;
  EXPECT_GE(polls, 12 + 12 + 32);  // at least the outside transform: z, z and y slabs
  EXPECT_TRUE(late.complete());
  for (std::size_t v = 0; v < full.voxelCount(); ++v)
    ASSERT_EQ(late.voxelDistance({static_cast<int>(v % 32), static_cast<int>(v / 32 % 32),
                                  static_cast<int>(v / 1024)}),
              full.voxelDistance({static_cast<int>(v % 32), static_cast<int>(v / 32 % 32),
                                  static_cast<int>(v / 1024)}));
  // Expiring at any one of those polls stops the build, in the rasterization or in a pass.
  for (int poll = 1; poll <= polls; ++poll) {
    const Esdf cut(w, region, 0.25, expiresAtRead(poll, std::make_shared<int>(0)));
    EXPECT_FALSE(cut.complete()) << poll;
  }
  EXPECT_TRUE(Esdf(w, region, 0.25, expiresAtRead(polls + 1, std::make_shared<int>(0))).complete());
}

}  // namespace
}  // namespace tensegrone::world
