#pragma once
// The rolling planner the joint planner calls (docs/rolling.md): stage 1 SST over primitives
// (Alg. 7-9) to the neighbourhood of the goal, stage 2 takeoff-face search (Alg. 10) onto a
// required face, each with its fallbacks; or the exact reference search, selected by
// RollingSettings::planner.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/pose.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/status.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::rolling {

struct RollRequest {
  SurfaceId surface = kGround;
  Pose start;
  Vec2 goal = Vec2::Zero();
  double tolerance = 0.5;
  std::vector<FaceNodes> final_faces;  ///< empty = any face
  std::vector<Vec3> guide;             ///< optional guide polyline (from the roadmap)
  /// Added to the tensegrity's clearance for this request (an executive's execution margin).
  double extra_clearance = 0.0;
  bool post_pass = true;  ///< false: stages 2, 2a and the last resort skip the post-pass
  /// Optional: the leg's region in the plane (z ignored). The leg's ground fields and stage 1's
  /// sampling box stay inside it, so their size follows the leg, not the world; unset: the
  /// surface's box (the ground's: the bounds).
  std::optional<Aabb> region;
};

struct RolledStep {
  Pose pose;
  std::string primitive;  ///< "start" for step 0, else the primitive that made this roll
};

struct RollResult {
  /// kExactSolution: steps reach the goal as asked; kTimeout: the Termination expired first;
  /// kNoSolution: none found within the budgets (reason says why).
  PlannerStatus status = PlannerStatus::kNoSolution;
  /// Why kNoSolution: "goal enclosed", "no takeoff face reachable in the region", "start pose is
  /// not valid", "no plan within the reference search's budget"; empty otherwise.
  std::string reason;
  std::vector<RolledStep> steps;  ///< step 0 = start pose
  int rolls = 0;
  double length_m = 0;    ///< centre ground travel
  double duration_s = 0;  ///< sum of the rolls' durations (the library's)
  StopReason stopped_by = StopReason::kBudget;
  // Diagnostics (extra fields).
  int stage1_iterations = 0;
  int stage2_iterations = 0;
  long reference_expansions = 0;
  bool fallback_used = false;    ///< the last-resort weighted search ran
  bool enclosed_proven = false;  ///< the flood fill does not connect the start to the goal disc
  bool ok() const { return hasSolution(status); }  ///< with steps
};

class RollingPlanner {
 public:
  /// Builds the primitive library of spec (PrimitiveLibrary::fromSpec; no file is read).
  /// @throws InputError for a faulty library.
  RollingPlanner(const world::World& world, const Tensegrity& tensegrity,
                 const TensegritySpec& spec, RollingSettings settings);
  /// With a library already built.
  RollingPlanner(const world::World& world, const Tensegrity& tensegrity,
                 const TensegritySpec& spec, RollingSettings settings, PrimitiveLibrary library);
  ~RollingPlanner();

  /// Same request, same Rng state => same result, as long as `termination` does not expire.
  /// Thread-safe for distinct Rng objects.
  RollResult plan(const RollRequest& request, Rng& rng, const Termination& termination) const;

  const PrimitiveLibrary& library() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tensegrone::rolling
