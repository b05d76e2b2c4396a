#pragma once
// The exact reference search (docs/rolling.md "Reference search"): A* over (x, y, heading, face),
// one roll per edge, cost = rolls, states merged at a resolution in metres x degrees x face, with
// the admissible heuristic max(RollBound::rolls(gap to the goal), face-graph distance to a goal
// face, and with a geodesic field: its lower bound on the ground travel / the largest travel of one
// roll).
#include <vector>

#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/geodesic.hpp"
#include "tensegrone/rolling/roll_space.hpp"

namespace tensegrone::rolling {

struct SearchResult {
  bool ok = false;
  std::vector<PlanarState> states;  ///< start first, one roll apart
  long expansions = 0;
  bool exhausted = false;  ///< no state was left to expand: no path at this resolution
  StopReason stopped_by = StopReason::kBudget;
};

/// The search's merging resolution and budget (RollingSettings' reference_* for `planner:
/// reference`; each fallback of the rolling planner has its own).
struct SearchOptions {
  double resolution_m = 0.01;
  double resolution_deg = 1.0;
  int max_expansions = 400000;
};

/// How the search orders its states beyond the straight-line bound.
struct SearchGuidance {
  /// Built for this goal (radius = inner radius + clearance, min_top = bounding radius: the covered
  /// set holds every valid centre), or nullptr. Used only with the geometric library (a calibrated
  /// roll's end is not on the exact roll's straight ground track).
  const GeodesicField* field = nullptr;
  /// 1: exact (A*). Above 1: weighted best-first, f = g + weight * h with the estimate
  /// h = max(face-graph distance, gridDistance / RollBound::perRoll()) of `estimate` where it
  /// reaches the goal, else of `field`: fast, not optimal.
  double weight = 1.0;
  const GeodesicField* estimate = nullptr;
};

/// Optimal in rolls up to the merging resolution, within options.max_expansions (with
/// guidance.weight 1). A state whose cell the field does not connect to the goal is never expanded.
SearchResult referenceSearch(const RollSpace& space, const RollBound& bound,
                             const PlanarState& start, const RollGoal& goal,
                             const SearchOptions& options, const Termination& termination,
                             const SearchGuidance& guidance = {});

/// The largest ground travel of one roll of the library (the field's bound's yardstick).
double maxRollTravel(const PrimitiveLibrary& lib, const Tensegrity& t);

}  // namespace tensegrone::rolling
