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

namespace tensegrone {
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
};

/// The outcome of following one guide path.
struct Attempt {
  bool ok = false;
  std::string reason;
  std::vector<Segment> segments;
  double time_s = 0.0;  ///< plan clock at the end
  double roll_length_m = 0.0, fly_length_m = 0.0, climb_m = 0.0;
  int rolls = 0, flights = 0, landings = 0;
  double rolling_ms = 0.0, aerial_ms = 0.0;
};

double surfaceHeight(const world::World& world, SurfaceId id);
/// Largest circumradius of a face: the contact nodes lie this far from the centre's projection.
double footprintRadius(const Tensegrity& geometry);

Pose startPose(const LegContext& ctx);
Attempt followGuidePath(const LegContext& ctx, const GuidePath& guide, const Pose& start, Rng& rng);
Plan assemblePlan(const LegContext& ctx, Attempt attempt, const GuidePath& guide);
/// Why the roadmap holds no guide path (e.g. "goal enclosed on surface 3").
std::string noGuidePathReason(const LegContext& ctx, const Roadmap& roadmap);

}  // namespace tensegrone::planner
