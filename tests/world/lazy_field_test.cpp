// The lazy exact field of long legs (world::LazyDistanceField) against the exact shapes and finite
// differences.
#include <gtest/gtest.h>

#include <cmath>

#include "tensegrone/core/random.hpp"
#include "tensegrone/world/esdf.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::world {
namespace {

WorldSpec pillarsAndBlock() {
  WorldSpec w;
  w.bounds = Aabb{Vec3(0, 0, 0), Vec3(10, 10, 6)};
  Obstacle c;
  c.type = ShapeType::kCylinder;
  c.center = Vec3(3, 4, 0);
  c.radius = 0.7;
  c.z_min = 0;
  c.z_max = 4;
  w.obstacles.push_back(c);
  Obstacle b;
  b.type = ShapeType::kBox;
  b.center = Vec3(7, 6, 1.5);
  b.size = Vec3(2, 1.5, 3);
  b.yaw_deg = 30;
  w.obstacles.push_back(b);
  return w;
}

// Every voxel centre holds min(exact signed distance, cap), computed once.
TEST(LazyDistanceField, VoxelValuesAreTheExactDistanceCapped) {
  const World w(pillarsAndBlock());
  const double cap = 1.5;
  const LazyDistanceField f(w, Vec3::Zero(), 0.25, Eigen::Vector3i(40, 40, 24), cap);
  int capped = 0, inside = 0;
  for (int k = 0; k < 24; k += 3)
    for (int j = 0; j < 40; j += 2)
      for (int i = 0; i < 40; i += 2) {
        const Eigen::Vector3i v(i, j, k);
        const Vec3 c = (v.cast<double>().array() + 0.5).matrix() * 0.25;
        const double exact = std::min(w.signedDistance(c), cap);
        ASSERT_NEAR(f.voxelDistance(v), exact, 1e-12) << c.transpose();
        capped += exact == cap;
        inside += exact < 0;
      }
  EXPECT_GT(capped, 0);
  EXPECT_GT(inside, 0);
  const std::size_t n = f.computed();
  EXPECT_DOUBLE_EQ(f.voxelDistance(Eigen::Vector3i(2, 2, 3)), f.voxelDistance({2, 2, 3}));
  EXPECT_EQ(f.computed(), n);  // asked before: from the cache
}

// The interpolated gradient is the derivative of the interpolated distance (central differences,
// away from voxel-centre planes where the trilinear field has kinks).
TEST(LazyDistanceField, GradientMatchesFiniteDifferences) {
  const World w(pillarsAndBlock());
  const LazyDistanceField f(w, Vec3::Zero(), 0.25, Eigen::Vector3i(40, 40, 24), 2.0);
  Rng rng(5);
  for (int n = 0; n < 200; ++n) {
    const Vec3 p(rng.uniform(1, 9), rng.uniform(1, 9), rng.uniform(0.5, 5));
    Vec3 g;
    f.distance(p, &g);
    const double h = 1e-6;
    for (int a = 0; a < 3; ++a) {
      const double u = p[a] / 0.25 - 0.5;
      if (std::abs(u - std::round(u)) < 1e-3) continue;
      const Vec3 e = Vec3::Unit(a) * h;
      const double fd = (f.distance(p + e) - f.distance(p - e)) / (2 * h);
      ASSERT_NEAR(g[a], fd, 1e-5) << p.transpose() << " axis " << a;
    }
  }
}

// Within a voxel of an obstacle's surface the interpolated field is close to the exact distance.
TEST(LazyDistanceField, InterpolationStaysNearTheExactDistance) {
  const World w(pillarsAndBlock());
  const LazyDistanceField f(w, Vec3::Zero(), 0.2, Eigen::Vector3i(50, 50, 30), 3.0);
  Rng rng(9);
  for (int n = 0; n < 300; ++n) {
    const Vec3 p(rng.uniform(1, 9), rng.uniform(1, 9), rng.uniform(0.5, 5));
    const double exact = w.signedDistance(p);
    if (exact > 2.5) continue;
    // A distance field is 1-Lipschitz: every centre around p lies within sqrt(3) * 0.2 of it, so
    // their interpolation errs by at most that much.
    EXPECT_NEAR(f.distance(p), exact, std::sqrt(3.0) * 0.2 + 1e-9) << p.transpose();
  }
}

}  // namespace
}  // namespace tensegrone::world
