#pragma once
// Time allocation from max_vel and max_acc and the initial control points of the flight's B-spline
// (paper Sec. 4.1.3: the reduced path is the optimizer's initial solution).
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone::aerial {

/// Rest-to-rest motion along a path of `length` with speed <= max_vel and |acceleration| <=
/// max_acc: accelerate, cruise, brake (a triangle when the path is too short to reach max_vel).
struct RestToRestProfile {
  double length = 0.0;
  double max_vel = 1.0;
  double max_acc = 1.0;
  double duration() const;
  /// Distance travelled after t seconds (clamped to [0, duration]).
  double distanceAt(double t) const;
};

double polylineLength(const std::vector<Vec3>& polyline);
/// The point at arc length s along the polyline (clamped to its ends). @pre polyline not empty
Vec3 pointAtArcLength(const std::vector<Vec3>& polyline, double s);

/// Control points for pieces travelled one after another, each from rest to rest: every piece is
/// sampled at parameter steps dt of its profile (stretched to a whole number of steps), and every
/// piece end is tripled, so the cubic curve passes it with v = a = 0 (the resting ends Q0 = Q1 = Q2
/// of plan.md).
struct InitialControlPoints {
  std::vector<Vec3> points;
  /// Per piece, the indices [first, last] of its inner samples (first > last when it has none).
  std::vector<std::pair<int, int>> inner;
};
/// @pre every piece has >= 1 point, consecutive pieces share their junction point, dt > 0
InitialControlPoints initialControlPoints(const std::vector<std::vector<Vec3>>& pieces, double dt,
                                          double max_vel, double max_acc);

/// The per-axis limit ratio of a cubic uniform B-spline from its derivative control points (eq. 13;
/// the convex hull bounds the curve): max(max|Qdot|/max_vel, sqrt(max|Qddot|/max_acc)). Scaling dt
/// by it makes the curve feasible.
double limitRatio(const std::vector<Vec3>& q, double dt, double max_vel, double max_acc);

}  // namespace tensegrone::aerial
