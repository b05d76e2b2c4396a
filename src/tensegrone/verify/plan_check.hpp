#pragma once
// The independent plan checker (docs/plan.md; the rules are written down in docs/verify.md).
// It uses only the world's exact geometry and the robot's node geometry, none of the planning code.
#include <string>
#include <vector>

#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::verify {

/// One broken rule, located by segment and step (or sample); -1 where it concerns the whole plan.
struct Violation {
  int segment = -1;
  int step = -1;
  std::string rule;  ///< short name of the rule in docs/verify.md, e.g. "roll.edge-fixed"
  std::string message;
  std::string str() const;
};

struct VerifyOptions {
  double tol_m = 1e-6;          ///< positions, heights, sample agreement
  double sweep_step_m = 0.002;  ///< no body point moves more than this between checked roll poses
  double clearance_tol_m = 0.002;  ///< clearances are verified to this tolerance
  double flight_step_m =
      0.002;  ///< flights are evaluated so the centre moves at most this per step
  double cost_rel_tol = 1e-3;
  /// Truth mode (verifyPlanInTruth): a roll's support plane may lie this far from the truth
  /// surface's height; 0 outside truth mode.
  double support_tol_m = 0.0;
};

/// Every rule the plan breaks (empty for a valid plan). @pre world was built from scenario.world.
std::vector<Violation> verifyPlan(const Scenario& scenario, const world::World& world,
                                  const Plan& plan, const VerifyOptions& options = {});

/// A plan made in another world (a map) checked against the analytic truth (docs/verify.md,
/// "Checking a map's plan against the truth"): the scenario and map digests are not compared, each
/// roll segment's `on` is replaced by the truth's surface under the body (plan.md labels of map
/// tops mean nothing here), its support plane must lie within support_tol_m of that surface, every
/// other rule is checked in the truth. @pre options.support_tol_m > 0.
std::vector<Violation> verifyPlanInTruth(const Scenario& truth, const world::World& world,
                                         const Plan& plan, const VerifyOptions& options);
/// The support tolerance derived from the map's resolution: half a cell and 5 mm (docs/verify.md).
double truthSupportTolerance(double map_resolution_m);

/// Uniform B-spline of plan.md: p(t) = sum Q_i N_{i,p}(t), knots t_j = (j - p) dt, evaluated by
/// de Boor's algorithm (order = 0 position, 1 velocity, 2 acceleration). t is clamped to the
/// domain.
Vec3 evalUniformBspline(const std::vector<Vec3>& control, int degree, double dt, double t,
                        int order = 0);
/// Duration (n - p) dt of a fly segment's curve.
double flightDuration(const FlySegment& fly);

}  // namespace tensegrone::verify
