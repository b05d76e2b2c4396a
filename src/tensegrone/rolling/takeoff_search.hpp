#pragma once
// Stage 2 of the rolling planner: the takeoff-face search (paper Alg. 10, random graph search with
// pruning): from stage 1's end near the target, roll until the contact face is a required face and
// the centre is within the tolerance, staying in an elliptical information set.
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/sst.hpp"

namespace tensegrone::rolling {

struct TakeoffResult {
  bool ok = false;
  RolledPath path;  ///< from the stage-2 start
  int iterations = 0;
  int nodes = 0;
  StopReason stopped_by = StopReason::kBudget;
};

/// Within settings.stage2_iterations. The information set is the ellipse with foci at the start and
/// the goal whose major axis is their distance + 2 (tolerance + stage2_ellipse_slack).
TakeoffResult takeoffSearch(const RollSpace& space, const PlanarState& start, const RollGoal& goal,
                            const RollingSettings& settings, Rng& rng,
                            const Termination& termination);

}  // namespace tensegrone::rolling
