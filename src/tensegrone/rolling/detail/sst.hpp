#pragma once
// Internal: stage 1 of the rolling planner, SST over motion primitives (paper Alg. 9) with
// guide-path sampling (Alg. 7) and primitive forward propagation (Alg. 8); docs/rolling.md.
#include <vector>

#include "tensegrone/core/random.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/detail/rolled_path.hpp"
#include "tensegrone/rolling/roll_space.hpp"

namespace tensegrone::rolling {

/// Stage 1's numbers (RollingSettings' of the same names, docs/rolling.md).
struct SstOptions {
  int iterations = 4000;        ///< N of Alg. 9
  int refine_iterations = 300;  ///< Alg. 9 is anytime: iterations kept after the first solution
  int lead_t = 3000;            ///< Alg. 7: iterations guided by the guide path
  double guide_radius = 1.5;    ///< Alg. 7: r
  double goal_bias = 0.1;       ///< Alg. 7 addition: share of samples drawn at the goal
  double delta_bn = 0.6;        ///< best-near radius
  double delta_s = 0.25;        ///< witness radius
  double delta_e = 0.2;         ///< Alg. 8: propagation stop distance
  double step_prop = 2.0;       ///< Alg. 8: Step_prop, the propagation target length
  int max_steps = 6;            ///< Alg. 8: tLengthMax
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
/// options.refine_iterations more iterations (anytime improvement), within options.iterations in
/// all. `guide` is a polyline in the plane (fewer than 2 points: the straight segment).
/// `sample_box` bounds the uniform samples (the surface's extent).
SstResult sst(const RollSpace& space, const PlanarState& start, const RollGoal& region,
              const std::vector<Vec2>& guide, const Aabb& sample_box, const SstOptions& options,
              Rng& rng, const Termination& termination);

}  // namespace tensegrone::rolling
