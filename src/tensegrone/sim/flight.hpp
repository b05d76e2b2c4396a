#pragma once
// Flights and landings (docs/sim.md, Flight): the octocopter merges with its rod pair, tracks the
// plan's B-spline in absolute coordinates with the curve's acceleration as feed-forward and the
// body's attitude held, from wherever the body is; then it lands and the body settles.
#include "tensegrone/core/plan.hpp"
#include "tensegrone/sim/roll.hpp"

namespace tensegrone::sim {

struct FlightResult {
  double max_error_m = 0.0;  ///< |measured centre - curve| over the flight
  double rms_error_m = 0.0;
  bool settled = false;
  MeasuredPose landed;
};

/// @throws Unstable.
FlightResult executeFlight(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics,
                           const FlySegment& fly, Watch* watch = nullptr);

}  // namespace tensegrone::sim
