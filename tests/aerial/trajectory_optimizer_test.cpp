#include "tensegrone/aerial/trajectory_optimizer.hpp"

#include <gtest/gtest.h>

#include "tensegrone/core/bspline.hpp"
#include "tensegrone/core/random.hpp"

namespace tensegrone::aerial {
namespace {

std::vector<Vec3> wigglyPoints(Rng& rng, int n, double spread) {
  std::vector<Vec3> q(n);
  for (int i = 0; i < n; ++i)
    q[i] = Vec3(0.5 * i, 0, 2) + spread * Vec3(rng.normal(), rng.normal(), rng.normal());
  return q;
}

/// A sphere obstacle of radius 1 at c, as a configuration-space distance with its gradient.
DistanceField sphereField(const Vec3& c) {
  return [c](const Vec3& q, Vec3* g) {
    const Vec3 d = q - c;
    if (g) *g = d.normalized();
    return d.norm() - 1.0;
  };
}

using CostFn = std::function<double(const std::vector<Vec3>&, std::vector<Vec3>&)>;

void expectGradientMatchesFiniteDifferences(const CostFn& f, std::vector<Vec3> q, int first,
                                            int last) {
  std::vector<Vec3> grad(q.size(), Vec3::Zero());
  f(q, grad);
  const double h = 1e-6;
  for (int i = first; i <= last; ++i) {
    for (int mu = 0; mu < 3; ++mu) {
      std::vector<Vec3> scratch(q.size(), Vec3::Zero());
      const double x = q[i][mu];
      q[i][mu] = x + h;
      const double fp = f(q, scratch);
      q[i][mu] = x - h;
      const double fm = f(q, scratch);
      q[i][mu] = x;
      const double fd = (fp - fm) / (2 * h);
      EXPECT_NEAR(grad[i][mu], fd, 1e-4 * (1.0 + std::abs(fd))) << "point " << i << " axis " << mu;
    }
  }
}

TEST(Penalty, Eq12) {
  double d = 0;
  EXPECT_DOUBLE_EQ(penalty(1.0, 3.0, &d), 4.0);
  EXPECT_DOUBLE_EQ(d, -4.0);
  EXPECT_DOUBLE_EQ(penalty(3.0, 1.0, &d), 0.0);
  EXPECT_DOUBLE_EQ(d, 0.0);
}

TEST(CostTerms, SmoothnessGradientMatchesFiniteDifferences) {
  Rng rng(1);
  const auto q = wigglyPoints(rng, 10, 0.4);
  expectGradientMatchesFiniteDifferences(
      [](const auto& x, auto& g) { return smoothnessCost(x, g); }, q, 0, 9);
}

TEST(CostTerms, FeasibilityGradientMatchesFiniteDifferences) {
  Rng rng(2);
  const auto q = wigglyPoints(rng, 12, 0.5);
  // dt small enough that most velocity and acceleration control points exceed the limits.
  const CostFn f = [](const auto& x, auto& g) { return feasibilityCost(x, 0.2, 2.0, 2.0, g); };
  std::vector<Vec3> g(q.size(), Vec3::Zero());
  EXPECT_GT(f(q, g), 0.0);
  expectGradientMatchesFiniteDifferences(f, q, 0, 11);
}

TEST(CostTerms, FeasibilityIsZeroWithinLimits) {
  std::vector<Vec3> q;
  for (int i = 0; i < 8; ++i) q.push_back(Vec3(0.1 * i, 0.05 * i, 0));
  std::vector<Vec3> g(q.size(), Vec3::Zero());
  EXPECT_EQ(feasibilityCost(q, 0.1, 2.0, 2.0, g), 0.0);  // v = (1, 0.5, 0) per axis, a = 0
}

TEST(CostTerms, EsdfCollisionGradientMatchesFiniteDifferences) {
  Rng rng(3);
  const auto q = wigglyPoints(rng, 10, 0.3);
  const PointCollisionCost c = esdfCollisionCost(sphereField(Vec3(2.2, 0.3, 2.1)), 0.5);
  const CostFn f = [&](const auto& x, auto& g) {
    return trajectoryCost(x, 2, 7, 0.3, OptimizerWeights{0.0, 1.0, 0.0, 2.0, 2.0}, c, g);
  };
  std::vector<Vec3> g;
  EXPECT_GT(f(q, g), 0.0);
  expectGradientMatchesFiniteDifferences(f, q, 2, 7);
}

TEST(CostTerms, GuidedCollisionGradientMatchesFiniteDifferences) {
  Rng rng(4);
  const auto q = wigglyPoints(rng, 8, 0.3);
  std::vector<GuideAnchor> anchors;
  for (int i = 2; i <= 5; ++i)
    anchors.push_back({i, q[i] + Vec3(0.3, 0.4, 0.1), Vec3(0.3, 0.4, 0.1).normalized()});
  anchors.push_back({5, q[5] + Vec3(0, 0, -0.2), Vec3(0, 0, -1)});
  const PointCollisionCost c = guidedCollisionCost(anchors);
  const CostFn f = [&](const auto& x, auto& g) {
    return trajectoryCost(x, 1, 6, 0.4, OptimizerWeights{1.0, 10.0, 1.0, 2.0, 2.0}, c, g);
  };
  expectGradientMatchesFiniteDifferences(f, q, 1, 6);
  std::vector<Vec3> g;
  Vec3 gp = Vec3::Zero();
  EXPECT_NEAR(c(5, q[5], &gp), 0.26 + 0.2 * 0.2,
              1e-12);  // |offset|^2 = 0.26, plus the second anchor
}

TEST(Optimizer, PushesAStraightLineOutOfASphereAndKeepsEndsFixed) {
  // Control points along x through a unit sphere at (3, 0.1, 2); ends fixed as rest states.
  std::vector<Vec3> q;
  for (int i = 0; i <= 12; ++i) q.push_back(Vec3(0.5 * i, 0, 2));
  q[1] = q[2] = q[0];
  q[11] = q[10] = q[12];
  const Vec3 c(3.0, 0.1, 2.0);
  const OptimizerWeights w{1.0, 100.0, 1.0, 2.0, 2.0};
  const OptimizeResult r = optimizeTrajectory(
      q, 3, 9, 0.5, w, esdfCollisionCost(sphereField(c), 0.2), 200, Termination());
  EXPECT_LT(r.cost, r.initial_cost);
  for (int i : {0, 1, 2, 10, 11, 12}) EXPECT_EQ(r.control_points[i], q[i]);
  for (int i = 3; i <= 9; ++i) EXPECT_GT((r.control_points[i] - c).norm() - 1.0, 0.1) << i;
  const UniformBspline curve(r.control_points, 0.5, 3);
  for (int k = 0; k <= 200; ++k)
    EXPECT_GT((curve.evaluate(curve.duration() * k / 200) - c).norm(), 1.0);
}

TEST(Optimizer, ExpiredTerminationKeepsTheStartingPoint) {
  Rng rng(8);
  const auto q = wigglyPoints(rng, 10, 0.3);
  const auto now = Termination::Clock::now();
  const Termination past(now - std::chrono::seconds(1), [now] { return now; });
  const OptimizeResult r = optimizeTrajectory(q, 3, 6, 0.3, OptimizerWeights{}, nullptr, 100, past);
  EXPECT_EQ(r.stopped, "time limit");
  EXPECT_EQ(r.control_points, q);
}

}  // namespace
}  // namespace tensegrone::aerial
