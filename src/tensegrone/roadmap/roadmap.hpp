#pragma once
// The joint terrestrial-aerial roadmap (paper Sec. 3): labeled sampling (Alg. 1), a visibility
// roadmap of guards and bridges kept distinct by the UVD test (Alg. 2-5), and guide paths searched
// on the air-only, terrestrial-only and joint mode graphs.
#include <limits>

#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/termination.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::roadmap {

/// What the roadmap is asked for. All positions are body-centre positions: on a surface the centre
/// lies `centre_height` above it.
struct RoadmapQuery {
  Vec3 start = Vec3::Zero();
  SurfaceId start_surface = kGround;
  Vec3 goal = Vec3::Zero();
  SurfaceId goal_surface = kGround;  ///< kAir for a hover goal
  bool can_roll = true;
  bool can_fly = true;
  /// The sphere through the body's nodes (planner::bodyFigures): no default, it is the robot's; it
  /// is the body's extent in flight and while rolling alike.
  double body_radius = std::numeric_limits<double>::quiet_NaN();
  double footprint_radius = 0.2;    ///< disk that must be supported while rolling
  double centre_height = 0.339;     ///< resting centre height above a surface
  double rolling_clearance = 0.05;  ///< gap the body keeps from obstacles while rolling
  double aerial_clearance = 0.2;    ///< gap beyond body_radius in flight
  EnergyModel energy;
};

/// Builds the roadmap (Alg. 5) and searches each of the robot's mode graphs for up to
/// settings.k_paths topologically distinct guide paths, each pulled tight (guide_shortening.hpp)
/// and ranked on its shortened cost. Roadmap.guide_paths holds every graph's paths, cheapest first;
/// node 0 is the start, node 1 the goal. Deterministic for a given rng state as long as
/// `termination` does not expire.
/// @throws std::invalid_argument when query.body_radius is not set (> 0).
/// @pre the start and goal are body-centre positions on (or, for a hover goal, in) their spaces.
Roadmap buildRoadmap(const world::World& world, const RoadmapQuery& query,
                     const RoadmapSettings& settings, Rng& rng, const Termination& termination);

}  // namespace tensegrone::roadmap
