// Shapes against independent oracles: dense sampling of each boundary, winding-number inside tests.
#include "tensegrone/world/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

using testing::lShape;
using testing::makeBox;
using testing::makeCylinder;
using testing::makePrism;
using testing::makeSphere;

constexpr double kStep = 0.02;  // boundary sample spacing: the oracle is within kStep of exact

/// Winding number of the polygon around q (nonzero = inside): independent of the even-odd test.
int winding(const std::vector<Vec2>& poly, const Vec2& q) {
  int w = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const double side = (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
    if (a.y() <= q.y() && b.y() > q.y() && side > 0) ++w;
    if (a.y() > q.y() && b.y() <= q.y() && side < 0) --w;
  }
  return w;
}

std::vector<Vec2> outline(const Obstacle& o) {
  if (o.type == ShapeType::kPrism) return o.polygon;
  const double a = deg2rad(o.yaw_deg);
  const Eigen::Rotation2Dd rot(a);
  std::vector<Vec2> p;
  for (const Vec2& s : {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)}) {
    p.push_back(o.center.head<2>() + rot * Vec2(0.5 * s.cwiseProduct(o.size.head<2>())));
  }
  return p;
}

bool insideOracle(const Obstacle& o, const Vec3& p) {
  if (o.type == ShapeType::kSphere) return (p - o.center).norm() < o.radius;
  const Aabb b = boundingBox(o);
  if (p.z() <= b.min.z() || p.z() >= b.max.z()) return false;
  if (o.type == ShapeType::kCylinder) return (p - o.center).head<2>().norm() < o.radius;
  return winding(outline(o), p.head<2>()) != 0;
}

/// Points on the boundary, about kStep apart.
std::vector<Vec3> boundarySamples(const Obstacle& o) {
  std::vector<Vec3> out;
  const Aabb b = boundingBox(o);
  if (o.type == ShapeType::kSphere) {
    const int n = static_cast<int>(kPi * o.radius / kStep) + 1;
    for (int i = 0; i <= n; ++i) {
      const double th = kPi * i / n;
      const int m = std::max(1, static_cast<int>(2 * kPi * o.radius * std::sin(th) / kStep));
      for (int j = 0; j < m; ++j) {
        const double ph = 2 * kPi * j / m;
        out.push_back(o.center + o.radius * Vec3(std::sin(th) * std::cos(ph),
                                                 std::sin(th) * std::sin(ph), std::cos(th)));
      }
    }
    return out;
  }
  const int nz = static_cast<int>((b.max.z() - b.min.z()) / kStep) + 1;
  auto wall = [&](const Vec2& xy) {
    for (int k = 0; k <= nz; ++k)
      out.emplace_back(xy.x(), xy.y(), b.min.z() + (b.max.z() - b.min.z()) * k / nz);
  };
  if (o.type == ShapeType::kCylinder) {
    const int n = static_cast<int>(2 * kPi * o.radius / kStep) + 1;
    for (int i = 0; i < n; ++i) {
      wall(o.center.head<2>() +
           o.radius * Vec2(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)));
    }
  } else {
    const std::vector<Vec2> poly = outline(o);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i], c = poly[(i + 1) % poly.size()];
      const int n = static_cast<int>((c - a).norm() / kStep) + 1;
      for (int t = 0; t < n; ++t) wall(a + (c - a) * t / n);
    }
  }
  for (double x = b.min.x(); x <= b.max.x(); x += kStep) {  // the caps
    for (double y = b.min.y(); y <= b.max.y(); y += kStep) {
      const Vec3 q(x, y, 0.5 * (b.min.z() + b.max.z()));
      if (!insideOracle(o, q)) continue;
      out.emplace_back(x, y, b.min.z());
      out.emplace_back(x, y, b.max.z());
    }
  }
  return out;
}

void checkAgainstOracle(const Obstacle& o, std::uint64_t seed) {
  const std::vector<Vec3> samples = boundarySamples(o);
  const Aabb b = boundingBox(o);
  Rng rng(seed);
  int inside = 0;
  for (int t = 0; t < 60; ++t) {
    const Vec3 p(rng.uniform(b.min.x() - 1, b.max.x() + 1),
                 rng.uniform(b.min.y() - 1, b.max.y() + 1),
                 rng.uniform(b.min.z() - 1, b.max.z() + 1));
    const DistanceResult r = signedDistance(o, p);
    double oracle = std::numeric_limits<double>::infinity();
    for (const Vec3& s : samples) oracle = std::min(oracle, (s - p).norm());
    // No boundary sample is nearer than the claimed distance, and one is within the sample spacing.
    EXPECT_GE(oracle, std::abs(r.distance) - 1e-9) << p.transpose();
    EXPECT_LE(oracle, std::abs(r.distance) + kStep) << p.transpose();
    EXPECT_EQ(r.distance < 0, insideOracle(o, p)) << p.transpose();
    inside += r.distance < 0;
    EXPECT_NEAR((r.closest - p).norm(), std::abs(r.distance), 1e-9);
    EXPECT_NEAR(signedDistance(o, r.closest).distance, 0.0, 1e-9);  // on the boundary
  }
  EXPECT_GT(inside, 0);  // both signs were exercised
  EXPECT_LT(inside, 60);
}

TEST(Shapes, BoxWithYawMatchesSampledBoundary) {
  checkAgainstOracle(makeBox({1, 2, 1}, {2, 1, 1.5}, 30), 1);
  checkAgainstOracle(makeBox({0, 0, 0.5}, {1, 3, 1}, -120), 2);
}

TEST(Shapes, CylinderMatchesSampledBoundary) {
  checkAgainstOracle(makeCylinder({1, -1}, 0.8, 0, 2), 3);
}

TEST(Shapes, SphereMatchesSampledBoundary) { checkAgainstOracle(makeSphere({0, 1, 2}, 1.1), 4); }

TEST(Shapes, NonConvexPrismEitherOrientation) {
  checkAgainstOracle(makePrism(lShape({0, 0}, false), 0, 1.5), 5);
  checkAgainstOracle(makePrism(lShape({0, 0}, true), 0, 1.5), 6);
}

TEST(Shapes, AnalyticCases) {
  const Obstacle box = makeBox({0, 0, 1}, {2, 4, 2}, 90);  // rotated: 4 along x, 2 along y
  EXPECT_NEAR(signedDistance(box, {3, 0, 1}).distance, 1.0, 1e-12);
  EXPECT_NEAR(signedDistance(box, {0, 0, 1}).distance, -1.0, 1e-12);
  EXPECT_NEAR(signedDistance(box, {3, 2, 3}).distance, std::sqrt(3.0), 1e-12);
  const Obstacle cyl = makeCylinder({0, 0}, 1, 0, 2);
  EXPECT_NEAR(signedDistance(cyl, {0, 0, 1.5}).distance, -0.5, 1e-12);  // nearer the top cap
  EXPECT_NEAR(signedDistance(cyl, {4, 0, 6}).distance, 5.0, 1e-12);
  const Obstacle l = makePrism(lShape({0, 0}, true), 0, 1);
  EXPECT_NEAR(signedDistance(l, {1.5, 1.5, 0.5}).distance, 0.7,
              1e-12);  // in the notch, nearest the lower arm
}

TEST(Shapes, BoundsTopAndFootprints) {
  const Obstacle box = makeBox({0, 0, 1}, {2, 2, 2}, 45);
  const Aabb b = boundingBox(box);
  EXPECT_NEAR(b.max.x(), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b.min.z(), 0.0, 1e-12);
  EXPECT_NEAR(topHeight(box), 2.0, 1e-12);
  EXPECT_NEAR(footprintArea(box), 4.0, 1e-12);
  EXPECT_NEAR(footprintSignedDistance(box, {0, 0}), -1.0, 1e-12);
  EXPECT_NEAR(footprintSignedDistance(box, {2, 0}), 2.0 - std::sqrt(2.0), 1e-12);
  const Obstacle l = makePrism(lShape({0, 0}, true), 0, 3);
  EXPECT_NEAR(footprintArea(l), 2 * 0.8 + 0.7 * 1.2, 1e-12);
  EXPECT_NEAR(topHeight(l), 3.0, 1e-12);
  EXPECT_NEAR(footprintSignedDistance(l, {2.3, 1.2}), 0.5, 1e-12);  // outside the corner (2, 0.8)
  const Obstacle cyl = makeCylinder({1, 1}, 0.5, 0, 2);
  EXPECT_NEAR(footprintArea(cyl), kPi * 0.25, 1e-12);
  const Obstacle s = makeSphere({0, 0, 3}, 1);
  EXPECT_TRUE(std::isnan(topHeight(s)));
  EXPECT_EQ(footprintArea(s), 0.0);
  EXPECT_TRUE(std::isinf(footprintSignedDistance(s, {0, 0})));
  EXPECT_NEAR(boundingBox(s).min.z(), 2.0, 1e-12);
}

// The prepared obstacle (yaw computed once) gives the same distances and closest points as the
// per-call function, for all four shapes, inside and outside, above and below.
TEST(Shapes, PreparedObstacleMatchesSignedDistance) {
  Rng rng(11);
  int inside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Obstacle o = testing::randomObstacle(rng, trial % 5, Vec3(0, 0, 1), 1.0);
    const PreparedObstacle prepared(o);
    for (int k = 0; k < 25; ++k) {
      const double w = k % 2 == 0 ? 0.8 : 3.0;  // near (often inside) or anywhere around
      const Vec3 p(rng.uniform(-w, w), rng.uniform(-w, w), 1.0 + rng.uniform(-w, w));
      const DistanceResult a = signedDistance(o, p);
      const DistanceResult b = prepared.signedDistance(p);
      EXPECT_EQ(a.distance, b.distance);
      EXPECT_EQ(a.closest, b.closest);
      EXPECT_NEAR(prepared.distance(p), a.distance, 1e-12) << trial << " " << k;
      inside += a.distance < 0.0;
    }
  }
  EXPECT_GT(inside, 100);  // the samples cover the inside too
}

}  // namespace
}  // namespace tensegrone::world
