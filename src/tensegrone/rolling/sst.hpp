#pragma once
// Stage 1 of the rolling planner: SST over motion primitives (paper Alg. 9) with guide-path
// sampling (Alg. 7) and primitive forward propagation (Alg. 8).
#include <string>
#include <vector>

#include "tensegrone/core/random.hpp"
#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/roll_space.hpp"

namespace tensegrone::rolling {

/// A rolled path: states one roll apart (start first) and the primitive that made each roll.
struct RolledPath {
  std::vector<PlanarState> states;
  std::vector<std::string> primitives;  ///< primitives[i] made states[i + 1]
  int rolls() const { return static_cast<int>(states.size()) - 1; }
};

struct SstResult {
  bool ok = false;
  /// Paths into the goal region, cheapest first (at most 8), each from the start.
  std::vector<RolledPath> paths;
  int iterations = 0;
  int tree_size = 0;  ///< nodes alive at the end (active and inactive)
  StopReason stopped_by = StopReason::kBudget;
};

/// Runs SST from `start` until a node lies in `region` (its faces decide too), then for
/// settings.sst_refine_iterations more iterations (anytime improvement), within
/// settings.sst_iterations in all. `guide` is a polyline in the plane (empty: the straight
/// segment). `sample_box` bounds the uniform samples (the surface's extent).
SstResult sst(const RollSpace& space, const PlanarState& start, const RollGoal& region,
              const std::vector<Vec2>& guide, const Aabb& sample_box,
              const RollingSettings& settings, Rng& rng, const Termination& termination);

}  // namespace tensegrone::rolling
