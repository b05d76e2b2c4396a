#include "tensegrone/core/bspline.hpp"

#include <gtest/gtest.h>

#include "tensegrone/core/random.hpp"

namespace tensegrone {
namespace {

std::vector<Vec3> randomPoints(Rng& rng, int n) {
  std::vector<Vec3> q(n);
  for (auto& p : q) p = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0, 5));
  return q;
}

TEST(UniformBspline, KnotConventionOfPlanSpec) {
  const UniformBspline c(std::vector<Vec3>(7, Vec3::Zero()), 0.25, 3);
  EXPECT_DOUBLE_EQ(c.knot(0), -0.75);  // t_j = (j - p) dt
  EXPECT_DOUBLE_EQ(c.knot(3), 0.0);
  EXPECT_DOUBLE_EQ(c.knot(7 + 3), 7 * 0.25);
  EXPECT_DOUBLE_EQ(c.duration(), (7 - 3) * 0.25);
}

TEST(UniformBspline, CubicBasisKnownValues) {
  // The uniform cubic basis at a knot is (1/6, 4/6, 1/6, 0), at mid-span (1/48, 23/48, 23/48,
  // 1/48).
  const UniformBspline c(std::vector<Vec3>(8, Vec3::Zero()), 0.5, 3);
  double n[4];
  EXPECT_EQ(c.basis(1.0, n), 5);
  EXPECT_NEAR(n[0], 1.0 / 6, 1e-14);
  EXPECT_NEAR(n[1], 4.0 / 6, 1e-14);
  EXPECT_NEAR(n[2], 1.0 / 6, 1e-14);
  EXPECT_NEAR(n[3], 0.0, 1e-14);
  c.basis(1.25, n);
  EXPECT_NEAR(n[0], 1.0 / 48, 1e-14);
  EXPECT_NEAR(n[1], 23.0 / 48, 1e-14);
  EXPECT_NEAR(n[2], 23.0 / 48, 1e-14);
  EXPECT_NEAR(n[3], 1.0 / 48, 1e-14);
}

TEST(UniformBspline, BasisMatchesCoxDeBoorRecursionAndPartitionOfUnity) {
  for (int p = 1; p <= 5; ++p) {
    const int n = p + 6;
    const double dt = 0.3;
    const UniformBspline c(std::vector<Vec3>(n, Vec3::Zero()), dt, p);
    for (int k = 0; k <= 200; ++k) {
      const double t = c.duration() * k / 200.0;
      double v[16];
      const int s = c.basis(t, v);
      double sum = 0.0;
      for (int r = 0; r <= p; ++r) {
        EXPECT_GE(v[r], -1e-15);
        EXPECT_NEAR(v[r], coxDeBoor(s - p + r, p, t, p, dt, n), 1e-12) << "p " << p << " t " << t;
        sum += v[r];
      }
      double all = 0.0;  // every basis function by the recursion: partition of unity
      for (int i = 0; i < n; ++i) all += coxDeBoor(i, p, t, p, dt, n);
      EXPECT_NEAR(sum, 1.0, 1e-12);
      EXPECT_NEAR(all, 1.0, 1e-12);
    }
  }
}

TEST(UniformBspline, DerivativesMatchFiniteDifferences) {
  Rng rng(7);
  const UniformBspline c(randomPoints(rng, 12), 0.4, 3);
  const UniformBspline v = c.derivative();
  const UniformBspline a = v.derivative();
  EXPECT_EQ(v.degree(), 2);
  EXPECT_DOUBLE_EQ(v.duration(), c.duration());
  const double h = 1e-5;
  for (int k = 1; k < 100; ++k) {
    const double t = c.duration() * (k + 0.37) / 101.0;
    const Vec3 fd_v = (c.evaluate(t + h) - c.evaluate(t - h)) / (2 * h);
    const Vec3 fd_a = (v.evaluate(t + h) - v.evaluate(t - h)) / (2 * h);
    EXPECT_LT((fd_v - v.evaluate(t)).norm(), 1e-6 * (1 + fd_v.norm())) << t;
    EXPECT_LT((fd_a - a.evaluate(t)).norm(), 1e-5 * (1 + fd_a.norm())) << t;
  }
}

TEST(UniformBspline, RestingEndsGiveZeroVelocityAndAcceleration) {
  Rng rng(3);
  std::vector<Vec3> q = randomPoints(rng, 10);
  q[1] = q[2] = q[0];
  q[8] = q[9] = q[7];
  const UniformBspline c(q, 0.3, 3);
  const UniformBspline v = c.derivative();
  const UniformBspline a = v.derivative();
  EXPECT_LT((c.evaluate(0) - q[0]).norm(), 1e-12);
  EXPECT_LT((c.evaluate(c.duration()) - q[9]).norm(), 1e-12);
  for (double t : {0.0, c.duration()}) {
    EXPECT_LT(v.evaluate(t).norm(), 1e-12);
    EXPECT_LT(a.evaluate(t).norm(), 1e-12);
  }
}

TEST(UniformBspline, ConvexHullOfDerivativeControlPointsBoundsVelocity) {
  Rng rng(11);
  const UniformBspline c(randomPoints(rng, 15), 0.5, 3);
  const UniformBspline v = c.derivative();
  Vec3 bound = Vec3::Zero();
  for (const Vec3& d : v.controlPoints()) bound = bound.cwiseMax(d.cwiseAbs());
  for (int k = 0; k <= 1000; ++k) {
    const Vec3 vt = v.evaluate(c.duration() * k / 1000.0);
    EXPECT_TRUE((vt.cwiseAbs().array() <= bound.array() + 1e-12).all());
  }
}

TEST(UniformBspline, DenseSamplesAgreeWithCurveAndRespectStep) {
  Rng rng(5);
  const UniformBspline c(randomPoints(rng, 9), 0.37, 3);
  const auto s = denseSamples(c, 0.05);
  ASSERT_GE(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.front().t, 0.0);
  EXPECT_DOUBLE_EQ(s.back().t, c.duration());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(s[i].t - s[i - 1].t, 0.05 + 1e-12);
    }
    EXPECT_LT((s[i].p - c.evaluate(s[i].t)).norm(), 1e-12);
  }
}

TEST(UniformBspline, RejectsBadInput) {
  EXPECT_THROW(UniformBspline(std::vector<Vec3>(3, Vec3::Zero()), 0.1, 3), std::invalid_argument);
  EXPECT_THROW(UniformBspline(std::vector<Vec3>(5, Vec3::Zero()), 0.0, 3), std::invalid_argument);
}

}  // namespace
}  // namespace tensegrone
