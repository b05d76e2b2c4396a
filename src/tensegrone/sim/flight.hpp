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

/// What a landing on a face does to the body by itself (landingDrift): its turn, and its centre's
/// move in the face's frame (x along the face's yaw).
struct LandingDrift {
  double turn_deg = 0.0;
  Vec2 shift_m = Vec2::Zero();
};

/// The planned landing: the face the plan lands on, its yaw (docs/scenario.md), and the drift a
/// landing on that face gives, which the flight steers against.
struct LandingTarget {
  FaceNodes face{0, 0, 0};
  double yaw_deg = 0.0;
  LandingDrift drift;
};

/// With `landing`, the held attitude is turned about the vertical, smoothly over the curve, by the
/// planned yaw less the landing face's yaw measured at take-off and less the drift's turn, and the
/// curve's end is moved against the drift's shift (docs/sim.md, Flights); without, the take-off
/// attitude is held and the curve flown as it is. @throws Unstable.
FlightResult executeFlight(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics,
                           const FlySegment& fly, Watch* watch = nullptr,
                           const LandingTarget* landing = nullptr);

/// The drift of a landing on `face`: a vertical hop of 0.75 L from rest on `face` on flat ground
/// with `physics` (the nominal body), landed against taken off, both still. None when the hop lands
/// on another face. @throws Unstable.
LandingDrift landingDrift(const Tensegrity& body, const PhysicsSpec& physics,
                          const FaceNodes& face);

}  // namespace tensegrone::sim
