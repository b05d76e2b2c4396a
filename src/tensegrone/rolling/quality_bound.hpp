#pragma once
// The yardsticks of a plan's quality (docs/benchmarks.md "Plans against their bounds"): the fewest
// rolls and the least energy any plan of a scenario can have, obstacle-aware and computed without
// the roadmap or its guide.
#include "tensegrone/core/scenario.hpp"

namespace tensegrone {
class Tensegrity;
}
namespace tensegrone::world {
class World;
}

namespace tensegrone::rolling {

/// The best progress per roll over long distances on open ground, in metres: the exhaustive best
/// 14-roll distance over 14 (docs/tensegrity.md "How fast rolling can be": 0.2934 L at 45°,
/// 0.2965 L at 48.19°, 0.2817 L at 31.89°), for the geometric rolls of `t`. Displacements add, so
/// no sequence of n rolls covers more than ceil(n / 14) times the 14-roll best; this rate divides a
/// geodesic into a bound on rolls. Costly (6 x 3^14 roll sequences, about a second): computed once
/// per apex angle and rod length and kept.
double bestProgressPerRoll(const Tensegrity& t);

/// The shortest ground path of the body's centre from `start` into the disc of `tolerance` around
/// `goal`, measured on the flood fill of the ground (rolling::GeodesicField, cells of `cell` m)
/// for a centre that keeps the body's inner radius plus `clearance` from the obstacles reaching the
/// bounding radius and the inner radius from the bounds' sides (every valid centre does): the
/// length of its string-pulled descent path. The fill's free cells hold every valid centre, so the
/// set is a little larger than the free space (shorter paths); the string pulling over cell
/// centres leaves the path a little longer than that set's shortest (docs/benchmarks.md gives
/// the figures). +inf when the ground does not join them.
double groundGeodesic(const world::World& w, const Tensegrity& t, double clearance,
                      const Vec2& start, const Vec2& goal, double tolerance, double cell = 0.05);

/// Fewest rolls of any ground path of the centre: the geodesic bound over the best progress per
/// roll, rounded up. -1 when the ground does not join start and goal.
int rollsBound(double geodesic_bound_m, double progress_per_roll_m);

/// A lower bound on the energy of any plan of `s` (core/scenario.hpp EnergyModel): the cheaper of
/// a plan that never flies (roll_per_m times the ground geodesic, +inf when the goal is not on the
/// ground or the robot cannot roll) and one that flies at least once (a takeoff, a landing unless
/// the goal hovers, and the straight line between start and goal at the cheaper mode's price per
/// metre; +inf when it cannot fly).
double energyBound(const Scenario& s, double ground_geodesic_m);

}  // namespace tensegrone::rolling
