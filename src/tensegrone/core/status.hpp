#pragma once
// Why a computation stopped and what a planner's run gave, one type each for every planner
// (roadmap, rolling, aerial, joint). The texts files carry are io's (docs/plan.md,
// docs/roadmap.md).

namespace tensegrone {

/// Why a computation stopped.
enum class StopReason {
  kNone,          ///< it has not stopped (a Termination that has not expired)
  kBudget,        ///< its work budget (samples, iterations, expansions) was spent or sufficed
  kStall,         ///< the roadmap's stopping rule: many draws without a new guard or join
  kDeadline,      ///< a wall-clock limit expired
  kStopRequested  ///< the caller's stop flag was raised
};

/// What a planner's run gave, after OMPL's PlannerStatus, limited to what ours return.
enum class PlannerStatus {
  kExactSolution,        ///< a path that meets the goal as asked
  kApproximateSolution,  ///< a path that ends short of the goal (a flight truncated before an
                         ///< obstacle that holds its end point)
  kNoSolution,           ///< none found within the budgets, or none exists
  kTimeout               ///< the Termination expired before a solution was found
};

/// Whether `s` comes with a path.
constexpr bool hasSolution(PlannerStatus s) {
  return s == PlannerStatus::kExactSolution || s == PlannerStatus::kApproximateSolution;
}

}  // namespace tensegrone
