#pragma once
// Following one guide path leg by leg (the joint planner's inner loop), and assembling the plan.
#include <string>
#include <vector>

#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/pose.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/roadmap/query.hpp"

namespace tensegrone {
class PrimitiveLibrary;
class Tensegrity;
namespace world {
class World;
}
namespace rolling {
class RollingPlanner;
}
}  // namespace tensegrone

namespace tensegrone::planner {

struct LegContext {
  const Scenario& scenario;
  const world::World& world;
  const Tensegrity& geometry;
  const rolling::RollingPlanner& rolling;  ///< one per plan: it holds the primitive library
  const Termination& termination;
  /// A roll leg's fields and sampling stay within this margin of its start, target and guide
  /// (legRegionMargin); 0: the whole surface.
  double leg_margin = 0.0;
};

/// The outcome of following one guide path.
struct Attempt {
  bool ok = false;
  std::string reason;
  std::vector<Segment> segments;
  double time_s = 0.0;  ///< plan clock at the end
  double roll_length_m = 0.0, fly_length_m = 0.0, climb_m = 0.0;
  int rolls = 0, flights = 0, landings = 0;
  double roll_s = 0.0,
         flight_s = 0.0;        ///< time spent rolling and flying (docs/energy.md, Endurance)
  bool over_endurance = false;  ///< failed on max_roll_s or max_flight_s
  double rolling_ms = 0.0, aerial_ms = 0.0;
};

/// A guide path's rolling time if every roll covered the library's longest single roll and
/// lasted roll_s: a rough lower bound on what following it spends of robot.energy.max_roll_s (a
/// roll leg may be shortened below its guide), used to try first the guide paths that fit.
double estimatedRollingTime(const PrimitiveLibrary& library, const Scenario& scenario,
                            const GuidePath& guide);

/// Largest circumradius of a face: the contact nodes lie this far from the centre's projection on
/// the support (every node lies on the bounding sphere, so a face at centre height h has
/// circumradius sqrt(R^2 - h^2)); the disk the support must hold whichever face the robot rests on.
double footprintRadius(const Tensegrity& geometry);
/// What the roadmap needs of the body (docs/roadmap.md): the bounding radius, footprintRadius, and
/// the centre heights on `start_face` and on the goal face (the start face's when any will do).
roadmap::BodyFigures bodyFigures(const Tensegrity& geometry, const Scenario& scenario,
                                 const FaceNodes& start_face);

/// The margin of a roll leg's region: planner.roadmap.region_margin_m when it is > 0, else the
/// half width of the query corridor the roadmap ended in when that was not the whole world (the
/// default corridor of a local trip, docs/roadmap.md), else 0 (the whole surface): with the
/// roadmap's region on, a leg's cost follows the leg, not the world.
double legRegionMargin(const Scenario& scenario, const Roadmap& roadmap);

/// A long roll leg cut into pieces (with the region on): the guide polyline split at equal arc
/// lengths (in the plane) into the fewest pieces of at most `piece_m` each; every piece starts
/// where the last one ended (the first at the guide's start). A guide of at most 1.5 piece_m, or
/// piece_m <= 0, stays one piece.
std::vector<std::vector<Vec3>> rollPieces(const std::vector<Vec3>& guide, double piece_m);

Pose startPose(const LegContext& ctx);
Attempt followGuidePath(const LegContext& ctx, const GuidePath& guide, const Pose& start, Rng& rng);
Plan assemblePlan(const LegContext& ctx, Attempt attempt, const GuidePath& guide);
/// Why the roadmap holds no guide path (e.g. "goal enclosed on surface 3").
std::string noGuidePathReason(const LegContext& ctx, const Roadmap& roadmap);

}  // namespace tensegrone::planner
