#include "tensegrone/rolling/rolling_planner.hpp"

#include <algorithm>

#include "tensegrone/rolling/detail/stages.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {

struct RollingPlanner::Impl {
  const world::World& world;
  const Tensegrity& t;
  TensegritySpec spec;
  RollingSettings settings;
  StageOptions stages;
  PrimitiveLibrary library;
  RollBound bound;
};

RollingPlanner::RollingPlanner(const world::World& world, const Tensegrity& tensegrity,
                               const TensegritySpec& spec, RollingSettings settings)
    : RollingPlanner(world, tensegrity, spec, std::move(settings),
                     PrimitiveLibrary::fromSpec(tensegrity, spec)) {}

RollingPlanner::RollingPlanner(const world::World& world, const Tensegrity& tensegrity,
                               const TensegritySpec& spec, RollingSettings settings,
                               PrimitiveLibrary library)
    : impl_(new Impl{world, tensegrity, spec, settings, stageOptions(settings), library,
                     RollBound(tensegrity, library)}) {}

RollingPlanner::~RollingPlanner() = default;

const PrimitiveLibrary& RollingPlanner::library() const { return impl_->library; }

namespace {

RollResult fail(const std::string& reason, StopReason stopped) {
  RollResult r;
  const bool timed_out = stopped == StopReason::kDeadline || stopped == StopReason::kStopRequested;
  r.status = timed_out ? PlannerStatus::kTimeout : PlannerStatus::kNoSolution;
  if (!timed_out) r.reason = reason;
  r.stopped_by = stopped == StopReason::kNone ? StopReason::kBudget : stopped;
  return r;
}

/// A failed plan keeping the diagnostics gathered so far; the deadline may have run out during
/// the fallbacks, which then names the stop.
RollResult failAfter(const std::string& reason, StopReason stopped, const Termination& termination,
                     const RollResult& so_far) {
  RollResult f = fail(reason, termination.expired() ? termination.reason() : stopped);
  f.stage1_iterations = so_far.stage1_iterations;
  f.stage2_iterations = so_far.stage2_iterations;
  f.reference_expansions = so_far.reference_expansions;
  f.fallback_used = so_far.fallback_used;
  f.enclosed_proven = so_far.enclosed_proven;
  return f;
}

void finish(const RollSpace& space, const RolledPath& path, SurfaceId surface, RollResult* r) {
  r->status = PlannerStatus::kExactSolution;
  r->steps.push_back({space.pose(path.states[0]), "start"});
  r->steps[0].pose.surface = surface;
  for (std::size_t i = 1; i < path.states.size(); ++i) {
    r->steps.push_back({space.pose(path.states[i]), path.primitives[i - 1]});
    r->length_m += (path.states[i].xy - path.states[i - 1].xy).norm();
    r->duration_s +=
        space.library().outcome(path.states[i - 1].face, path.states[i].face).duration_s;
  }
  r->rolls = path.rolls();
}

/// Counts a stage's work into the result; true when it planned (the result is then complete).
bool record(const StageOutcome& o, const RollSpace& space, SurfaceId surface, RollResult* r) {
  r->reference_expansions += o.expansions;
  if (o.ok) finish(space, o.path, surface, r);
  return o.ok;
}

/// The last resort (1b / 2b of stages.hpp), then the post-pass.
bool tryLastResort(const StageContext& c, const StageOptions& o, const PlanarState& start,
                   LegFields* fields, SurfaceId surface, bool post_pass, RollResult* r) {
  StageOutcome last = lastResort(c, start, fields, o.last_resort);
  r->fallback_used = last.ran;
  r->enclosed_proven = last.enclosed;
  if (last.ok && post_pass) shortenPath(c, o.shortcut, o.improve, &last);
  return record(last, c.space, surface, r);
}

}  // namespace

RollResult RollingPlanner::plan(const RollRequest& req, Rng& rng,
                                const Termination& termination) const {
  const Impl& m = *impl_;
  const StageOptions& o = m.stages;
  const double clearance = m.spec.clearance + std::max(0.0, req.extra_clearance);
  const RollingCollision collision(m.world, m.t, req.surface, clearance);
  const RollSpace space(m.t, m.library, collision);
  PlanarState start = planarState(m.t, req.start);
  if (start.face < 0 || !collision.poseValid(space.pose(start)))
    return fail("start pose is not valid", StopReason::kBudget);
  RollGoal goal;
  goal.xy = req.goal;
  goal.tolerance = req.tolerance;
  for (const FaceNodes& f : req.final_faces)
    if (m.t.faceIndex(f) >= 0) goal.faces.push_back(m.t.faceIndex(f));
  std::sort(goal.faces.begin(), goal.faces.end());
  goal.faces.erase(std::unique(goal.faces.begin(), goal.faces.end()), goal.faces.end());
  if (!req.final_faces.empty() && goal.faces.empty())
    return fail("no takeoff face reachable in the region", StopReason::kBudget);

  RollResult r;
  const StageContext c{space, m.bound, goal, termination};
  LegFields fields(m.world, m.t, clearance, req.surface, o.geodesic_cell, goal,
                   req.region ? &*req.region : nullptr);
  if (m.settings.planner == RollingMethod::kReference) {
    const StageOutcome s = referenceStage(c, start, &fields, o.reference);
    if (!record(s, space, req.surface, &r))
      r = fail(s.exhausted ? "goal enclosed" : "no plan within the reference search's budget",
               s.stopped_by);
    r.reference_expansions = s.expansions;
    return r;
  }

  // 1. Stage 1 (Alg. 7-9): SST into the region around the goal.
  std::vector<Vec2> guide = stage1Guide(start, req.start.center.z(), req.guide, goal,
                                        o.geodesic_guide ? &fields : nullptr, o.guide_detour_ratio);
  const world::Surface* surf = m.world.surface(req.surface);
  Aabb box = surf != nullptr ? surf->box : m.world.bounds();
  if (req.region) {  // the leg's region, never empty: the start lies in it
    box.min.head<2>() = box.min.head<2>().cwiseMax(req.region->min.head<2>());
    box.max.head<2>() =
        box.max.head<2>().cwiseMin(req.region->max.head<2>()).cwiseMax(box.min.head<2>());
  }
  SstResult s1 = sst(space, start, stage1Region(goal, o.stage2_radius), guide, box, o.stage1, rng,
                     termination);
  r.stage1_iterations = s1.iterations;
  if (!s1.ok && s1.stopped_by == StopReason::kBudget && !req.guide.empty()) {
    // The body field's path that replaced the request's guide may pass where the sphere fits but
    // the rolls do not (docs/rolling.md): stage 1 again along the request's guide, whose
    // fallbacks then follow it (along the replaced guide they ran to the time limit).
    std::vector<Vec2> own = stage1Guide(start, req.start.center.z(), req.guide, goal, nullptr);
    if (own != guide) {
      guide = std::move(own);
      s1 = sst(space, start, stage1Region(goal, o.stage2_radius), guide, box, o.stage1, rng,
               termination);
      r.stage1_iterations += s1.iterations;
    }
  }
  if (!s1.ok) {
    // 1a, 1b: only when stage 1 spent its budget (not its time).
    if (s1.stopped_by == StopReason::kBudget &&
        (record(guideWindows(c, start, guide, o.guide_windows), space, req.surface, &r) ||
         tryLastResort(c, o, start, &fields, req.surface, req.post_pass, &r)))
      return r;
    return failAfter("goal enclosed", s1.stopped_by, termination, r);
  }
  // 2. Stage 2 (Alg. 10) from stage 1's cheapest ends, then the post-pass.
  StageOutcome s2 = takeoffStage(c, s1.paths, o.stage2, rng);
  r.stage2_iterations = s2.iterations;
  if (s2.ok) {
    if (req.post_pass) shortenPath(c, o.shortcut, o.improve, &s2);
    record(s2, space, req.surface, &r);
    r.stopped_by = s1.stopped_by == StopReason::kNone ? StopReason::kBudget : s1.stopped_by;
    return r;
  }
  StopReason stopped = s2.stopped_by;
  if (stopped == StopReason::kBudget) {  // 2a: coarse best-first from the cheapest stage-1 end
    StageOutcome fb = takeoffFallback(c, s1.paths[0], o.takeoff_fallback);
    if (fb.ok && req.post_pass) shortenPath(c, o.shortcut, o.improve, &fb);
    if (record(fb, space, req.surface, &r)) return r;
    stopped = fb.stopped_by;
  }
  if (stopped == StopReason::kBudget &&
      tryLastResort(c, o, start, &fields, req.surface, req.post_pass, &r))
    return r;  // 2b
  return failAfter("no takeoff face reachable in the region", stopped, termination, r);
}

}  // namespace tensegrone::rolling
