#pragma once
// The joint planner (paper Fig. 2): world -> roadmap guide paths -> for each guide path, leg by
// leg, rolling legs (two-stage: SST, then a search that ends on a takeoff face before a flight) and
// aerial legs (A* -> pruning -> B-spline optimization) from where the previous leg really ended.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/pose.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/status.hpp"
#include "tensegrone/core/termination.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::planner {

/// What a planning run gives back: a plan, or the reason there is none.
struct PlanOutcome {
  /// kExactSolution with a plan; kTimeout when the Termination or the roadmap's own
  /// max_time_s cut the run short before a plan; else kNoSolution.
  PlannerStatus status = PlannerStatus::kNoSolution;
  std::string reason;  ///< why no plan exists, e.g. "goal enclosed on surface 3"
  Plan plan;           ///< valid when solved()
  Roadmap roadmap;     ///< the roadmap the run searched (for output and the viewer)
  bool solved() const { return status == PlannerStatus::kExactSolution; }
};

class JointPlanner {
 public:
  /// Builds the world (timed as timing_ms.world). @pre scenario passed io's and verify's scenario
  /// rules.
  explicit JointPlanner(const Scenario& scenario);
  /// Plans in `world`, which the caller built from scenario.world (e.g. to check the scenario in
  /// it: then it is built once); `world_ms`, what that took, counts in timing_ms.world (with the
  /// rest of this constructor's set-up).
  JointPlanner(const Scenario& scenario, world::World world, double world_ms = 0.0);
  ~JointPlanner();

  /// Plans under `termination` (the scenario's time limit is the caller's to turn into one). The
  /// same scenario and seed give the same plan as long as `termination` does not expire. Anytime:
  /// after the first plan it follows up to planner.improve_attempts further guide paths whose
  /// roadmap cost lies below the best plan's energy, and returns the cheapest plan; every guide
  /// path tried (and why the search stopped) is in plan.attempts.
  PlanOutcome plan(const Termination& termination) const;

  const world::World& world() const;

 private:
  Roadmap roadmapWithGuidePaths(const Pose& start, const Termination& termination) const;
  bool worthTrying(const GuidePath& guide, double best_energy, int further, std::size_t g,
                   std::vector<std::string>& attempts) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tensegrone::planner
