#pragma once
// The aerial leg (paper Sec. 4.1, docs/aerial.md): take-off climb, then the front end (guided
// weighted A* over the leg's ESDF, longest-visible-path pruning), the back end (B-spline initial
// solution, L-BFGS optimization, time reallocation) and the exact flight check; landing descent.
#include <limits>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/status.hpp"
#include "tensegrone/core/termination.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::aerial {

struct AerialRequest {
  Vec3 start = Vec3::Zero();     ///< resting body centre at takeoff
  double start_support_z = 0.0;  ///< height of the surface it rests on
  Vec3 end = Vec3::Zero();       ///< resting centre at landing, or the hover point
  double end_support_z = 0.0;    ///< surface height at landing (ignored for a hover goal)
  bool hover_goal = false;
  std::vector<Vec3> guide;  ///< guide polyline from the roadmap (may be empty)
};

struct AerialRobot {
  AerialLimits limits;  ///< max_flight_s bounds this leg (pass what is left of the plan's budget)
  /// The sphere through the body's nodes (Tensegrity::boundingRadius): no default, it is the
  /// robot's.
  double bounding_radius = std::numeric_limits<double>::quiet_NaN();
};

struct AerialResult {
  /// kExactSolution: the flight ends at `end`; kApproximateSolution: `end` lay in an obstacle and
  /// the flight ends hovering at the last safe point; kTimeout: `stop` fired first; kNoSolution:
  /// no safe flight (reason says why).
  PlannerStatus status = PlannerStatus::kNoSolution;
  std::string reason;     ///< why no flight, or what was noticed ("end point in an obstacle: ...")
  FlySegment segment;     ///< t0 left 0: the caller sets it
  double length_m = 0.0;  ///< arc length
  double climb_m = 0.0;   ///< sum of rises
  double esdf_ms = 0.0, astar_ms = 0.0, prune_ms = 0.0, optimize_ms = 0.0;
  /// The same stages in this thread's CPU time (what a loaded machine's wall clock hides).
  double esdf_cpu_ms = 0.0, astar_cpu_ms = 0.0, prune_cpu_ms = 0.0, optimize_cpu_ms = 0.0;
  int astar_expansions = 0;
  /// Whether the leg's collision term used the lazy exact field (collision "esdf": voxels computed
  /// when asked about); false for collision "guided".
  bool used_lazy_field = false;
  std::vector<Vec3> astar_path;  ///< voxel centres of the A* path
  std::vector<Vec3> key_points;  ///< the reduced path (Sec. 4.1.2), climb and descent included
  bool ok() const { return hasSolution(status); }  ///< with a flight (exact or approximate)
};

/// Plans one flight leg. The curve starts at rest at `start`, climbs vertically (within 0.01 m of
/// the resting centre) until the centre is bounding_radius + clearance above the support, flies,
/// and descends vertically onto `end` (or stops at rest at a hover goal). Its distance field is a
/// lazy exact field over the voxels of the leg's box plus settings.esdf_margin (collision "esdf"),
/// or none (collision "guided"). A* and the optimizer poll `stop`; when it fires the status is
/// kTimeout and the reason "time limit". Every returned trajectory has been checked against the
/// exact shapes.
AerialResult planFlight(const world::World& world, const AerialRequest& request,
                        const AerialRobot& robot, const AerialSettings& settings,
                        const Termination& stop);

}  // namespace tensegrone::aerial
