#pragma once
// Internal: the rolling planner's stages, each with its own options (docs/rolling.md). In the order
// RollingPlanner tries them:
//   1. stage 1, SST over primitives (Alg. 7-9) into the region around the goal;
//      1a. guide windows: windowed exact search along the guide (when stage 1 spent its budget);
//      1b. last resort: weighted best-first search from the start;
//   2. stage 2, the takeoff-face search (Alg. 10) from stage 1's cheapest ends;
//      2a. takeoff fallback: coarse best-first search from the cheapest stage-1 end;
//      2b. last resort (as 1b).
// Stage 2, 2a and the last resort end with the shortcut post-pass and the improvement pass. 1a-2b
// are additions to the paper.
#include <memory>
#include <optional>
#include <vector>

#include "tensegrone/core/random.hpp"
#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/detail/rolled_path.hpp"
#include "tensegrone/rolling/detail/shortcut.hpp"
#include "tensegrone/rolling/detail/sst.hpp"
#include "tensegrone/rolling/detail/takeoff_search.hpp"
#include "tensegrone/rolling/geodesic.hpp"
#include "tensegrone/rolling/reference_search.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::rolling {

struct GuideWindowOptions {
  double spacing = 2.0;  ///< waypoints along the guide, m (0 = off)
  double radius = 0.5;   ///< a waypoint is reached within this
  int max_skips = 2;     ///< unreachable waypoints skipped in a row
  SearchOptions search;  ///< per window
};

struct LastResortOptions {
  double weight = 2.0;   ///< f = g + weight * h (at least 1 + 1e-9: never the exact search)
  SearchOptions search;  ///< max_expansions 0 = off
};

/// Every stage's options. The one place RollingSettings' fields meet the stages.
struct StageOptions {
  SearchOptions reference;     ///< `planner: reference`: the exact search alone
  double geodesic_cell = 0.1;  ///< the flood fills' cells (0 = no field)
  bool geodesic_guide = true;  ///< stage 1 without a guide follows the body field's path
  /// Stage 1 follows the body field's path instead of a request guide it beats by this ratio
  /// (stage1Guide); 0 = always the request's.
  double guide_detour_ratio = 0.9;
  double stage2_radius = 1.5;  ///< stage 1's region around the goal when a face is required
  SstOptions stage1;           ///< Alg. 7-9
  GuideWindowOptions guide_windows;
  TakeoffOptions stage2;           ///< Alg. 10
  SearchOptions takeoff_fallback;  ///< 0.05 m x 5 deg, 10 x stage 2's iterations
  LastResortOptions last_resort;
  ShortcutOptions shortcut;
  ImproveOptions improve;  ///< after the post-pass (shortcut.hpp)
};
StageOptions stageOptions(const RollingSettings& settings);

/// The request's two flood fills of the ground, each built on first use (nullptr off the ground
/// or with cell 0): `cover` for a centre keeping the inner radius + clearance from the obstacles
/// reaching the bounding radius (its free cells hold every valid centre: a bound), `body` for a
/// centre keeping the bounding radius + clearance (where the body fits whatever its face and
/// heading: the guide and the last resort's estimate).
class LegFields {
 public:
  /// `window`: the leg's region (RollRequest::region), nullptr for the whole bounds.
  LegFields(const world::World& w, const Tensegrity& t, double clearance, SurfaceId surface,
            double cell, const RollGoal& goal, const Aabb* window = nullptr);
  ~LegFields();
  const GeodesicField* cover();
  const GeodesicField* body();
  /// The body's geodesic path from `from` (the cover's when the body's does not connect); none
  /// when the straight segment keeps the body clear (sampled every 5 cm at the centre's height).
  /// `strict`: through cells whose centres keep the body clear (narrow gaps the coarse cells
  /// would pass are closed).
  std::vector<Vec2> guide(const Vec2& from, double z, bool strict = false);

 private:
  bool straightClear(const Vec2& from, double z) const;
  const GeodesicField* get(double radius, std::unique_ptr<GeodesicField>* f);
  const world::World& w_;
  const Tensegrity& t_;
  double clearance_, cell_;
  RollGoal goal_;
  std::optional<Aabb> window_;
  std::unique_ptr<GeodesicField> cover_, body_;
};

/// What every stage of one request shares.
struct StageContext {
  const RollSpace& space;
  const RollBound& bound;
  const RollGoal& goal;  ///< the request's goal (with its required faces)
  const Termination& termination;
};

/// What a stage hands back. `path` runs from the request's start into the goal.
struct StageOutcome {
  bool ran = false;  ///< the stage's preconditions held and it searched
  bool ok = false;
  RolledPath path;
  long expansions = 0;  ///< of the exact searches it ran
  int iterations = 0;   ///< of the randomized search (stage 2)
  StopReason stopped_by = StopReason::kBudget;
  bool enclosed = false;   ///< last resort: the cover field does not connect the start to the goal
  bool exhausted = false;  ///< the exact search ran out of states (no path at its resolution)
};

/// Stage 1's target: the goal itself when any face will do, else the disc of stage2_radius (at
/// least the tolerance) around it, on any face.
RollGoal stage1Region(const RollGoal& goal, double stage2_radius);

/// Stage 1's guide polyline: the start, the request's guide (else, with `fields`, the body's
/// geodesic path), the goal. With `fields` and a request guide longer than the straight segment
/// over `detour_ratio` (in (0, 1]; 0 = never), the body's geodesic path instead when it is shorter
/// than `detour_ratio` times the request's.
std::vector<Vec2> stage1Guide(const PlanarState& start, double start_z,
                              const std::vector<Vec3>& request_guide, const RollGoal& goal,
                              LegFields* fields, double detour_ratio = 0.0);

/// 1a. Runs only with spacing > 0 and a guide with a point between the start and the goal.
StageOutcome guideWindows(const StageContext& c, const PlanarState& start,
                          const std::vector<Vec2>& guide, const GuideWindowOptions& o);

/// 2. Alg. 10 from each stage-1 end in order, until one reaches a required face (or a search
/// stops on the clock). The path is the stage-1 path joined with stage 2's; no post-pass.
StageOutcome takeoffStage(const StageContext& c, const std::vector<RolledPath>& ends,
                          const TakeoffOptions& o, Rng& rng);

/// 2a. From the end of `end` (a stage-1 path); the path is `end` joined with the search's.
StageOutcome takeoffFallback(const StageContext& c, const RolledPath& end, const SearchOptions& o);

/// 1b / 2b. From `start` with SearchGuidance{cover, weight, body}; does not run when off or past
/// the deadline, stops at once (enclosed) when the cover field does not connect the start.
StageOutcome lastResort(const StageContext& c, const PlanarState& start, LegFields* fields,
                        const LastResortOptions& o);

/// The exact reference search alone (`planner: reference`), pruned by the cover field.
StageOutcome referenceStage(const StageContext& c, const PlanarState& start, LegFields* fields,
                            const SearchOptions& o);

/// The post-pass on a stage's path, then the improvement pass (their expansions added to `out`'s).
void shortenPath(const StageContext& c, const ShortcutOptions& o, const ImproveOptions& improve,
                 StageOutcome* out);

}  // namespace tensegrone::rolling
