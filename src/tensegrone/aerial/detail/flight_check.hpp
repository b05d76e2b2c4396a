#pragma once
// The exact check of one flight curve against the shapes (docs/plan.md's take-off and landing
// corridors and clearance), the last word on every trajectory the back end returns.
#include <string>

#include "tensegrone/aerial/detail/leg_frame.hpp"
#include "tensegrone/core/bspline.hpp"

namespace tensegrone::aerial {

struct FlightCheck {
  bool ok = true;
  std::string why;  ///< the first rule broken: take-off corridor, landing corridor or collision
  double length = 0.0, climb = 0.0;
};

/// Dense samples no more than 0.02 m apart; a sample must keep the clearance plus 0.01 m, so the
/// curve between samples keeps it too. Below the corridor heights the bounding sphere may touch
/// only its support and must stay within plan_format::kClimbCorridorM of the resting centre.
FlightCheck checkFlight(const world::World& world, const LegFrame& f, const UniformBspline& curve);

}  // namespace tensegrone::aerial
