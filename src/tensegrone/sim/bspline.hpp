#pragma once
// Evaluation of a plan's flight curve (docs/plan.md's uniform B-spline and knot convention).
#include "tensegrone/core/plan.hpp"

namespace tensegrone::sim {

/// Derivative `order` (0 = position) of the flight's curve at t seconds from takeoff, t clamped to
/// [0, duration].
Vec3 flightCurve(const FlySegment& fly, double t, int order = 0);
/// (n - p) * knot interval.
double flightDuration(const FlySegment& fly);

}  // namespace tensegrone::sim
