// World::segmentClear against a certified brute-force oracle: the least signed distance along the
// segment by branch and bound over t (the distance is 1-Lipschitz in space, so a sample bounds its
// neighbourhood), over every obstacle, in random worlds of every shape (yawed boxes, cylinders,
// spheres, convex and non-convex prisms).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "tensegrone/world/detail/segment.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"
#include "test_worlds.hpp"

namespace tensegrone::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The oracle's minimum is within this much above the true one (m), and the verdicts are checked
/// this far on either side of it (m).
constexpr double kOracleTolerance = 1e-7;
constexpr double kMargin = 1e-6;
constexpr int kOracleEvaluations = 200000;
/// The band around an exactly known least distance in which grazing verdicts are checked (m).
constexpr double kGrazing = 1e-8;

/// Brute force over every obstacle but those of component `skip` (kAir: none).
double bruteDistance(const WorldSpec& spec, const World& w, const Vec3& p, SurfaceId skip) {
  double best = kInf;
  for (int k = 0; k < static_cast<int>(spec.obstacles.size()); ++k) {
    if (skip != kAir && w.surfaceOfObstacle(k) == skip) continue;
    best = std::min(best, signedDistance(spec.obstacles[k], p).distance);
  }
  return best;
}

/// The least of f over [0, 1], within kOracleTolerance above it, for f `lipschitz`-Lipschitz:
/// an interval whose midpoint value minus the Lipschitz bound over its half-width cannot beat the
/// best value so far by the tolerance is dropped, otherwise halved. NaN when that takes more than
/// kOracleEvaluations (a long stretch at the least distance: the caller skips the segment).
template <class F>
double certifiedMinimum(const F& f, double lipschitz) {
  double best = std::min(f(0.0), f(1.0));
  std::vector<std::pair<double, double>> open{{0.0, 1.0}};
  for (int evaluations = 0; !open.empty(); ++evaluations) {
    if (evaluations > kOracleEvaluations) return std::numeric_limits<double>::quiet_NaN();
    const auto [t0, t1] = open.back();
    open.pop_back();
    const double tm = 0.5 * (t0 + t1);
    const double fm = f(tm);
    best = std::min(best, fm);
    if (fm - lipschitz * 0.5 * (t1 - t0) >= best - kOracleTolerance) continue;
    open.emplace_back(t0, tm);
    open.emplace_back(tm, t1);
  }
  return best;
}

double oracleMinimum(const WorldSpec& spec, const World& w, const Vec3& a, const Vec3& b,
                     SurfaceId skip) {
  const auto f = [&](double t) { return bruteDistance(spec, w, a + t * (b - a), skip); };
  return certifiedMinimum(f, std::max((b - a).norm(), 1e-12));
}

/// A random world of every shape type with some rollable tops (for `ignore`).
WorldSpec mixedWorld(std::uint64_t seed, int n, double side) {
  WorldSpec spec = testing::randomWorld(seed, n, side);
  for (std::size_t k = 0; k < spec.obstacles.size(); k += 3)
    spec.obstacles[k].top_rollable = spec.obstacles[k].type != ShapeType::kSphere;
  return spec;
}

struct Tally {
  int clear = 0, blocked = 0, skipped = 0;
};

/// Checks segmentClear at clearances just below and just above the segment's certified least
/// distance m (when m > 0), and at a random clearance decided by the oracle with a margin.
void checkSegment(const WorldSpec& spec, const World& w, const Vec3& a, const Vec3& b,
                  SurfaceId ignore, Rng& rng, Tally& tally) {
  const SurfaceId skip = ignore == kAir ? kAir : w.surfaceOfObstacle(ignore);
  const double m = oracleMinimum(spec, w, a, b, skip);
  if (std::isnan(m)) {
    ++tally.skipped;
    return;
  }
  if (std::isinf(m)) {
    EXPECT_TRUE(w.segmentClear(a, b, 0.5, ignore));
    return;
  }
  const double margin = kMargin;  // far above the oracle's and the cylinder's tolerances
  if (m > margin) {
    EXPECT_TRUE(w.segmentClear(a, b, m - margin, ignore))
        << a.transpose() << " -> " << b.transpose() << " least " << m;
    ++tally.clear;
  }
  if (m + margin > 0.0) {
    EXPECT_FALSE(w.segmentClear(a, b, std::max(0.0, m + margin), ignore))
        << a.transpose() << " -> " << b.transpose() << " least " << m;
    ++tally.blocked;
  }
  const double c = rng.uniform(0.0, 1.0);
  if (std::abs(m - c) > margin) {
    EXPECT_EQ(w.segmentClear(a, b, c, ignore), m > c);
  }
}

TEST(SegmentClear, RandomSegmentsMatchTheCertifiedOracle) {
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const WorldSpec spec = mixedWorld(seed, 14, 12.0);
    const World w(spec);
    Rng rng(seed + 50);
    for (int t = 0; t < 100; ++t) {
      const Vec3 a(rng.uniform(-1, 13), rng.uniform(-1, 13), rng.uniform(-0.5, 4.5));
      const Vec3 b = a + Vec3(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-3, 3));
      const SurfaceId ignore = t % 4 == 0 ? 3 * (t / 4 % 5) : kAir;  // a rollable top
      checkSegment(spec, w, a, b, ignore, rng, tally);
    }
  }
  EXPECT_GT(tally.clear, 200);
  EXPECT_GT(tally.blocked, 200);
  EXPECT_LT(tally.skipped, 10);
}

// One convex obstacle, a segment through a point at distance delta from it along the outward
// normal of its nearest point, perpendicular to that normal: the tangent plane there supports the
// obstacle, so the segment's least distance is exactly delta (the grazing case, known exactly).
TEST(SegmentClear, GrazingSegmentsAtAKnownDistance) {
  Rng rng(71);
  int tested = 0;
  for (int t = 0; t < 2000; ++t) {
    const int kind = std::vector<int>{0, 1, 2, 4}[t % 4];  // box, cylinder, sphere, pentagon
    WorldSpec spec;
    spec.bounds.max = Vec3(12, 12, 4);
    spec.obstacles.push_back(testing::randomObstacle(rng, kind, Vec3(6, 6, 2), 2.0));
    const World w(spec);
    const Obstacle& o = spec.obstacles[0];
    const Vec3 far(rng.uniform(0, 12), rng.uniform(0, 12), rng.uniform(-1, 5));
    const DistanceResult s = signedDistance(o, far);
    if (!(s.distance > 1e-3)) continue;
    const Vec3 normal = (far - s.closest).normalized();
    const double delta = rng.uniform(0.0, 0.5);
    const Vec3 touch = s.closest + normal * delta;
    Vec3 along = normal.cross(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    if (along.norm() < 1e-3) continue;
    along *= rng.uniform(0.1, 4.0) / along.norm();
    const Vec3 a = touch - rng.uniform(0.0, 1.0) * along, b = a + along;
    const Vec3 a2 = touch - along, b2 = touch + along;  // touch inside the segment
    EXPECT_FALSE(w.segmentClear(a2, b2, delta + kGrazing)) << t << " delta " << delta;
    if (delta > kGrazing) {
      EXPECT_TRUE(w.segmentClear(a2, b2, delta - kGrazing)) << t;
      EXPECT_TRUE(w.segmentClear(a, b, delta - kGrazing)) << t;
    }
    ++tested;
  }
  EXPECT_GT(tested, 1500);
}

TEST(SegmentClear, ZeroLengthSegmentsAreThePointTest) {
  const WorldSpec spec = mixedWorld(21, 14, 12.0);
  const World w(spec);
  Rng rng(22);
  for (int t = 0; t < 400; ++t) {
    const Vec3 p(rng.uniform(-1, 13), rng.uniform(-1, 13), rng.uniform(-0.5, 4.5));
    const double d = bruteDistance(spec, w, p, kAir);
    const double c = rng.uniform(0.0, 1.0);
    if (std::abs(d - c) > 1e-9) {
      EXPECT_EQ(w.segmentClear(p, p, c), d > c) << p.transpose();
    }
  }
}

TEST(SegmentClear, SegmentsInsideObstaclesAreBlocked) {
  WorldSpec spec;
  spec.bounds.max = Vec3(40, 10, 6);
  spec.obstacles.push_back(testing::makeBox({5, 5, 2}, {4, 2, 4}, 35.0));
  spec.obstacles.push_back(testing::makeCylinder({15, 5}, 2.0, 0.0, 4.0));
  spec.obstacles.push_back(testing::makeSphere({25, 5, 2}, 2.0));
  spec.obstacles.push_back(testing::makePrism(testing::lShape({33, 4}, true), 0.0, 4.0));
  const World w(spec);
  for (double clearance : {0.0, 0.3}) {
    EXPECT_FALSE(w.segmentClear({4.8, 4.9, 2}, {5.2, 5.1, 2.5}, clearance));
    EXPECT_FALSE(w.segmentClear({14.5, 5, 1}, {15.5, 5.2, 3}, clearance));
    EXPECT_FALSE(w.segmentClear({25, 5, 2}, {25.5, 5, 2}, clearance));
    EXPECT_FALSE(w.segmentClear({33.2, 4.2, 1}, {34.5, 4.3, 3}, clearance));  // the L's foot
    EXPECT_FALSE(w.segmentClear({33.3, 4.5, 1}, {33.3, 4.5, 1}, clearance));  // a point inside
  }
  // Over the L's notch (inside its bounding box, outside the footprint): clear.
  EXPECT_TRUE(w.segmentClear({34.5, 5.5, 1}, {34.9, 5.9, 3}, 0.2));
  // Touching a face with clearance 0 is not clear; just beside it is.
  EXPECT_FALSE(w.segmentClear({3, 5, 4}, {7, 5, 4}, 0.0));
  EXPECT_TRUE(w.segmentClear({3, 5, 4 + 1e-9}, {7, 5, 4 + 1e-9}, 0.0));
}

TEST(SegmentClear, BoxDistanceIsExactOnAFlatFace) {
  // A segment parallel to a face at 0.3 m, and one crossing a corner's region diagonally.
  const Vec3 lo(0, 0, 0), hi(1, 2, 3);
  EXPECT_NEAR(detail::segmentBoxDistanceSquared({-1, 2.3, 1}, {3, 2.3, 2}, lo, hi), 0.09, 1e-15);
  EXPECT_NEAR(detail::segmentBoxDistanceSquared({2, 2, 4}, {1, 3, 4}, lo, hi), 0.5 + 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(detail::segmentBoxDistanceSquared({0.5, 1, 1}, {5, 5, 5}, lo, hi), 0.0);
  // A zero-width box (a rectangle): distance to its plane from a parallel segment.
  EXPECT_DOUBLE_EQ(detail::segmentBoxDistanceSquared({0.2, -0.5, 1}, {0.8, -0.5, 2}, Vec3(0, 0, 0),
                                                     Vec3(1, 0, 3)),
                   0.25);
  EXPECT_TRUE(detail::segmentMissesBox({-1, 2.3, 1}, {3, 2.3, 2}, lo, hi, 0.29));
  EXPECT_FALSE(detail::segmentMissesBox({-1, 2.3, 1}, {3, 2.3, 2}, lo, hi, 0.31));
}

}  // namespace
}  // namespace tensegrone::world
