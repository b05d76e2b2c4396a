#include "tensegrone/aerial/time_allocation.hpp"

#include <gtest/gtest.h>

#include "tensegrone/aerial/guided_astar.hpp"

namespace tensegrone::aerial {
namespace {

TEST(RestToRestProfile, TrapezoidAndTriangleKnownValues) {
  const RestToRestProfile trap{10.0, 2.0, 2.0};  // 1 s ramps of 1 m, 8 m cruise at 2 m/s
  EXPECT_DOUBLE_EQ(trap.duration(), 6.0);
  EXPECT_DOUBLE_EQ(trap.distanceAt(0.5), 0.25);
  EXPECT_DOUBLE_EQ(trap.distanceAt(3.0), 1.0 + 2.0 * 2.0);
  EXPECT_DOUBLE_EQ(trap.distanceAt(5.5), 10.0 - 0.25);
  EXPECT_DOUBLE_EQ(trap.distanceAt(7.0), 10.0);
  const RestToRestProfile tri{1.0, 2.0, 2.0};  // never reaches 2 m/s: peak sqrt(2) m/s
  EXPECT_NEAR(tri.duration(), 2.0 * std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(tri.distanceAt(tri.duration() / 2), 0.5, 1e-12);
}

TEST(InitialControlPoints, TriplesEveryPieceEndAndSamplesOnThePieces) {
  const std::vector<Vec3> climb{Vec3(0, 0, 0.3), Vec3(0, 0, 1.0)};
  const std::vector<Vec3> middle{Vec3(0, 0, 1.0), Vec3(6, 0, 1.0), Vec3(6, 4, 1.0)};
  const InitialControlPoints c = initialControlPoints({climb, middle}, 0.25, 2.0, 2.0);
  ASSERT_EQ(c.inner.size(), 2u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(c.points[i], climb.front());
  const auto [f0, l0] = c.inner[0];
  for (int i = f0; i <= l0; ++i)
    EXPECT_EQ(c.points[i].head<2>(), Vec2(0, 0));  // the climb is vertical
  for (int i = l0 + 1; i <= l0 + 3; ++i) EXPECT_EQ(c.points[i], climb.back());
  const auto [f1, l1] = c.inner[1];
  EXPECT_EQ(f1, l0 + 4);
  EXPECT_EQ(static_cast<int>(c.points.size()), l1 + 4);
  for (int i = f1; i <= l1; ++i) EXPECT_LT(distanceToPolyline(c.points[i], middle), 1e-12);
  for (int i = l1 + 1; i < static_cast<int>(c.points.size()); ++i)
    EXPECT_EQ(c.points[i], middle.back());
  // Sampled from a profile within the limits: the spacing never exceeds max_vel dt.
  for (std::size_t i = 1; i < c.points.size(); ++i)
    EXPECT_LE((c.points[i] - c.points[i - 1]).norm(), 0.5 + 1e-12);
}

TEST(LimitRatio, ScalingDtByItMakesTheCurveFeasible) {
  std::vector<Vec3> q{Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(4, 2, 0)};
  const double dt = 0.2;
  const double ratio = limitRatio(q, dt, 2.0, 2.0);
  EXPECT_NEAR(ratio, std::max(2.0 / 0.2 / 2.0, std::sqrt(2.0 / 0.04 / 2.0)),
              1e-12);  // max |Qdot| 10, |Qddot| 50
  EXPECT_NEAR(limitRatio(q, dt * ratio, 2.0, 2.0), 1.0, 1e-12);
}

}  // namespace
}  // namespace tensegrone::aerial
