#pragma once
// The closed-loop executive (docs/execute.md): runs a plan roll by roll and flight by flight,
// compares the measured pose with the plan after every roll and at every landing, and repairs:
// the rest of the leg with the rolling planner, else the rest of the mission with the joint
// planner, from the measured pose. It sees the body only through Robot (nodes in, commands out).
#include <string>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/trace.hpp"
#include "tensegrone/execute/fault_libraries.hpp"
#include "tensegrone/execute/faults.hpp"
#include "tensegrone/sim/simulator.hpp"

namespace tensegrone::execute {

/// When the measured pose counts as on the plan (docs/execute.md states the defaults' reasons).
struct Tolerance {
  double center_m = 0.15;  ///< xy distance of the measured centre from the planned one
  double yaw_deg = 20.0;
  // The face must match exactly.
};

struct ExecuteSettings {
  Tolerance tolerance;
  std::vector<InjectedFault> faults;
  std::vector<Obstacle> unknown_obstacles;  ///< in the simulated world only
  double sensing_range_m = 1.0;             ///< an unknown obstacle is seen within this range
  int max_replans = 100;                    ///< then the executive stops, at rest
  int max_failures_per_roll = 2;            ///< a roll that failed this often is lost
  bool avoid_unverified = false;  ///< repairs plan without the gait table's unverified rolls
  /// The robot's wait at rest for a leg repair, in simulated seconds: a fixed slot, not the
  /// measured planning time, so a trace's bytes do not depend on the machine (docs/execute.md).
  double leg_wait_s = 0.05;
  /// Added to the rolling clearance of the roll checks and the leg repairs: the simulated roll
  /// sweeps wider than the rigid one (docs/execute.md says how much was needed).
  double execution_margin = 0.15;
  bool local_repair = true;      ///< rejoin the plan a few rolls ahead before replanning the leg
  int max_final_approaches = 4;  ///< repairs to the goal after the last roll ended outside it
  /// Damaged bodies' libraries (readFaultLibraries): once the rolls' outcomes single out the
  /// suspect faults, the mission is replanned with theirs (docs/execute.md, Faults).
  std::vector<FaultLibrary> fault_libraries;
  int min_fault_evidence = 2;  ///< the suspects' score (docs/execute.md) before a switch
  /// After a switch found no plan off a takeoff face: leg repairs end on a takeoff face this near.
  double seek_takeoff_m = 3.0;
};

struct ClosedLoopRun {
  RunTrace trace;           ///< closed_loop set; replans filled
  Plan executed;            ///< the steps and flights the body really made (measured, snapped)
  double planning_s = 0.0;  ///< waited at rest for the planners, the fixed slots (in trace.sim_s)
};

/// The flight's stopping distance v^2 / (2 a) plus the aerial clearance plus the body's bounding
/// radius: an obstacle seen at this range can still be avoided (docs/execute.md).
double defaultSensingRange(const Scenario& scenario);
/// robot.sensing.range_m when the scenario gives it, else defaultSensingRange.
double sensingRange(const Scenario& scenario);

/// The robot's wait at rest for a mission replan: the joint planner's deadline (docs/execute.md).
double missionWaitSeconds(const Scenario& scenario);

/// One closed-loop run. @throws InputError for a model MuJoCo refuses.
ClosedLoopRun runClosedLoop(const Scenario& scenario, const Plan& plan, const GaitTable& gait,
                            const sim::RunSettings& run, const ExecuteSettings& settings);

}  // namespace tensegrone::execute
