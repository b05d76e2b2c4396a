#pragma once
// The exact reference search (issue 3, item 7): A* over (x, y, heading, face), one roll per edge,
// cost = rolls, states merged at reference_resolution_m x reference_resolution_deg x face, with the
// admissible heuristic max(RollBound::rolls(gap to the goal), face-graph distance to a goal face).
#include <vector>

#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/roll_space.hpp"

namespace tensegrone::rolling {

struct SearchResult {
  bool ok = false;
  std::vector<PlanarState> states;  ///< start first, one roll apart
  long expansions = 0;
  bool exhausted = false;  ///< no state was left to expand: no path at this resolution
  StopReason stopped_by = StopReason::kBudget;
};

/// Optimal in rolls up to the merging resolution, within settings.reference_max_expansions.
SearchResult referenceSearch(const RollSpace& space, const RollBound& bound,
                             const PlanarState& start, const RollGoal& goal,
                             const RollingSettings& settings, const Termination& termination);

}  // namespace tensegrone::rolling
