// The flight curve's evaluation against B-spline identities (independent of de Boor's steps):
// linear precision (control points Q_i = i d lie on a line: p(t) = (t / dt + (p - 1) / 2) d,
// velocity d / dt, no acceleration) and the resting ends of docs/plan.md (three equal points at
// each end).
#include <gtest/gtest.h>

#include "tensegrone/sim/bspline.hpp"

namespace tensegrone::sim {
namespace {

TEST(FlightCurve, LinearPrecisionAndDerivatives) {
  FlySegment f;
  f.degree = 3;
  f.knot_interval_s = 0.25;
  const Vec3 d(1.0, -2.0, 0.5);
  for (int i = 0; i < 9; ++i) f.control_points.push_back(i * d);
  EXPECT_NEAR(flightDuration(f), 6 * 0.25, 1e-15);
  for (double t : {0.0, 0.1, 0.25, 0.6, 1.1, 1.5}) {
    EXPECT_LT((flightCurve(f, t) - (t / 0.25 + 1.0) * d).norm(), 1e-12) << t;
    EXPECT_LT((flightCurve(f, t, 1) - d / 0.25).norm(), 1e-11) << t;
    EXPECT_LT(flightCurve(f, t, 2).norm(), 1e-9) << t;
  }
}

TEST(FlightCurve, RestingEndsAndClamping) {
  FlySegment f;
  f.knot_interval_s = 0.5;
  const Vec3 a(1, 2, 3), b(4, 0, 5);
  f.control_points = {a, a, a, Vec3(2, 2, 4), b, b, b};
  const double end = flightDuration(f);
  EXPECT_LT((flightCurve(f, 0.0) - a).norm(), 1e-12);
  EXPECT_LT((flightCurve(f, end) - b).norm(), 1e-12);
  EXPECT_LT(flightCurve(f, 0.0, 1).norm(), 1e-12);
  EXPECT_LT(flightCurve(f, end, 1).norm(), 1e-12);
  EXPECT_LT((flightCurve(f, end + 3.0) - b).norm(), 1e-12);  // clamped
  // Finite differences of the position agree with the derivative inside.
  const double h = 1e-6, t = 0.7;
  const Vec3 fd = (flightCurve(f, t + h) - flightCurve(f, t - h)) / (2 * h);
  EXPECT_LT((fd - flightCurve(f, t, 1)).norm(), 1e-6);
}

}  // namespace
}  // namespace tensegrone::sim
