#pragma once
// Internal: stage 2 of the rolling planner, the takeoff-face search (paper Alg. 10, random graph
// search with pruning): from stage 1's end near the target, roll until the contact face is a
// required face and the centre is within the tolerance, staying in an elliptical information set.
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/detail/rolled_path.hpp"

namespace tensegrone::rolling {

/// Stage 2's numbers (RollingSettings' stage2_iterations, stage2_random, stage2_ellipse_slack).
struct TakeoffOptions {
  int iterations = 3000;       ///< N of Alg. 10
  double random = 0.2;         ///< share of random (not greedy) control choices
  double ellipse_slack = 1.0;  ///< information ellipse: |F1F2| + 2 (tolerance + slack)
};

struct TakeoffResult {
  bool ok = false;
  RolledPath path;  ///< from the stage-2 start
  int iterations = 0;
  int nodes = 0;
  StopReason stopped_by = StopReason::kBudget;
};

/// Within options.iterations. The information set is the ellipse with foci at the start and the
/// goal whose major axis is their distance + 2 (tolerance + options.ellipse_slack).
TakeoffResult takeoffSearch(const RollSpace& space, const PlanarState& start, const RollGoal& goal,
                            const TakeoffOptions& options, Rng& rng,
                            const Termination& termination);

}  // namespace tensegrone::rolling
