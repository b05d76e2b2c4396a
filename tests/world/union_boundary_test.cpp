// Distance to the boundary of a union of footprints against a brute force: every outline sampled
// every millimetre, the samples inside another footprint dropped, the nearest remaining one taken.
#include "tensegrone/world/detail/union_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tensegrone/core/random.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

using testing::makeBox;
using testing::makeCylinder;

constexpr double kStep = 1e-3;

/// The footprint's outline as a closed polygon (a circle as 2 pi r / kStep points).
std::vector<Vec2> outline(const Obstacle& o) {
  std::vector<Vec2> p;
  if (o.type == ShapeType::kCylinder) {
    const int n = static_cast<int>(2.0 * kPi * o.radius / kStep) + 1;
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n;
      p.push_back(o.center.head<2>() + o.radius * Vec2(std::cos(a), std::sin(a)));
    }
    return p;
  }
  if (o.type == ShapeType::kPrism) return o.polygon;
  const double c = std::cos(deg2rad(o.yaw_deg)), s = std::sin(deg2rad(o.yaw_deg));
  for (const Vec2& u : {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)}) {
    const Vec2 local(u.x() * o.size.x() / 2, u.y() * o.size.y() / 2);
    p.push_back(o.center.head<2>() +
                Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y()));
  }
  return p;
}

/// Strictly inside (by more than 1e-9) the footprint: even-odd rule, or the circle.
bool inside(const Obstacle& o, const Vec2& q) {
  if (o.type == ShapeType::kCylinder) return (q - o.center.head<2>()).norm() < o.radius - 1e-9;
  const std::vector<Vec2> p = outline(o);
  bool in = false;
  double edge = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y() > q.y()) != (p[j].y() > q.y()) &&
        q.x() < p[j].x() + (q.y() - p[j].y()) * (p[i].x() - p[j].x()) / (p[i].y() - p[j].y()))
      in = !in;
    const Vec2 d = p[i] - p[j];
    const double t = std::clamp((q - p[j]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    edge = std::min(edge, (p[j] + t * d - q).norm());
  }
  return in && edge > 1e-9;
}

double bruteForce(const std::vector<Obstacle>& obs, const Vec2& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < obs.size(); ++k) {
    const std::vector<Vec2> p = outline(obs[k]);
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      const Vec2 d = p[i] - p[j];
      const int n = std::max(1, static_cast<int>(d.norm() / kStep));
      for (int s = 0; s < n; ++s) {
        const Vec2 x = p[j] + d * (static_cast<double>(s) / n);
        bool covered = false;
        for (std::size_t m = 0; m < obs.size() && !covered; ++m)
          covered = m != k && inside(obs[m], x);
        if (!covered) best = std::min(best, (x - q).norm());
      }
    }
  }
  return best;
}

std::vector<Obstacle> overlapping() {
  Obstacle prism;  // an L, not convex
  prism.type = ShapeType::kPrism;
  prism.polygon = {{2.5, 0}, {4.5, 0}, {4.5, 0.8}, {3.3, 0.8}, {3.3, 2.2}, {2.5, 2.2}};
  prism.z_max = 1;
  return {makeBox(Vec3(1.5, 1.0, 0.5), Vec3(2.0, 1.2, 1.0), 25.0),
          makeCylinder(Vec2(2.6, 1.6), 0.7, 0, 1), prism};
}

TEST(UnionBoundary, MatchesTheSampledOutlinesOfAnOverlappingUnion) {
  const std::vector<Obstacle> obs = overlapping();
  std::vector<const Obstacle*> fps;
  for (const Obstacle& o : obs) fps.push_back(&o);
  Rng rng(4);
  int in_union = 0;
  for (int i = 0; i < 150; ++i) {
    const Vec2 q(rng.uniform(-0.5, 5.0), rng.uniform(-0.7, 3.0));
    const double d = detail::distanceToUnionBoundary(fps, q);
    const double brute = bruteForce(obs, q);
    // The samples lie on the boundary (brute >= d) and every boundary point is within a step of
    // one (brute <= d + step).
    EXPECT_GE(brute, d - 1e-9) << q.transpose();
    EXPECT_LE(brute, d + kStep) << q.transpose();
    bool in = false;
    for (const Obstacle& o : obs) in = in || inside(o, q);
    in_union += in;
  }
  EXPECT_GT(in_union, 20);  // the queries cover both sides of the boundary
}

// The contract World::diskOnSurface relies on: a disk at q inside the union lies in it exactly up
// to that radius (checked on the disk's rim).
TEST(UnionBoundary, ADiskInsideTheUnionReachesExactlyTheBoundary) {
  const std::vector<Obstacle> obs = overlapping();
  std::vector<const Obstacle*> fps;
  for (const Obstacle& o : obs) fps.push_back(&o);
  const auto inUnion = [&](const Vec2& x) {
    for (const Obstacle& o : obs)
      if (inside(o, x)) return true;
    return false;
  };
  Rng rng(8);
  int tested = 0;
  for (int i = 0; i < 400 && tested < 60; ++i) {
    const Vec2 q(rng.uniform(0.0, 4.5), rng.uniform(0.0, 2.5));
    if (!inUnion(q)) continue;
    const double d = detail::distanceToUnionBoundary(fps, q);
    if (d < 0.01) continue;
    ++tested;
    bool rim_in = true, beyond_out = false;
    for (int k = 0; k < 720; ++k) {
      const Vec2 u(std::cos(2 * kPi * k / 720), std::sin(2 * kPi * k / 720));
      rim_in = rim_in && inUnion(q + 0.999 * d * u);
      beyond_out = beyond_out || !inUnion(q + (d + 0.003) * u);
    }
    EXPECT_TRUE(rim_in) << q.transpose() << " d " << d;
    EXPECT_TRUE(beyond_out) << q.transpose() << " d " << d;
  }
  EXPECT_GE(tested, 30);
}

TEST(UnionBoundary, TouchingTopsHaveNoSeam) {
  // Two boxes sharing the side x = 1 (to 1e-7): the seam is not boundary.
  const Obstacle a = makeBox(Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 1));
  const Obstacle b = makeBox(Vec3(1.5 + 1e-7, 0.5, 0.5), Vec3(1, 1, 1));
  const double d = detail::distanceToUnionBoundary({&a, &b}, Vec2(1.0, 0.5));
  EXPECT_NEAR(d, 0.5, 1e-6);
  // A single footprint: the distance to its own outline.
  EXPECT_NEAR(detail::distanceToUnionBoundary({&a}, Vec2(0.8, 0.5)), 0.2, 1e-12);
  const Obstacle c = makeCylinder(Vec2(0, 0), 1.0, 0, 1);
  EXPECT_NEAR(detail::distanceToUnionBoundary({&c}, Vec2(3, 4)), 4.0, 1e-12);
}

}  // namespace
}  // namespace tensegrone::world
