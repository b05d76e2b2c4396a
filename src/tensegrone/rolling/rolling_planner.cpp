#include "tensegrone/rolling/rolling_planner.hpp"

#include <algorithm>

#include "tensegrone/rolling/geodesic.hpp"
#include "tensegrone/rolling/reference_search.hpp"
#include "tensegrone/rolling/shortcut.hpp"
#include "tensegrone/rolling/takeoff_search.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {

struct RollingPlanner::Impl {
  const world::World& world;
  const Tensegrity& t;
  TensegritySpec spec;
  RollingSettings settings;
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
    : impl_(new Impl{world, tensegrity, spec, std::move(settings), library,
                     RollBound(tensegrity, library)}) {}

RollingPlanner::~RollingPlanner() = default;

const PrimitiveLibrary& RollingPlanner::library() const { return impl_->library; }

namespace {

RollResult fail(const std::string& reason, StopReason stopped) {
  RollResult r;
  r.reason = stopped == StopReason::kDeadline || stopped == StopReason::kStopRequested
                 ? "time limit"
                 : reason;
  r.stopped_by = stopped == StopReason::kNone ? StopReason::kBudget : stopped;
  return r;
}

void finish(const RollSpace& space, const RolledPath& path, SurfaceId surface, RollResult* r) {
  r->ok = true;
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

/// Joins stage 1's path and stage 2's continuation (which starts at stage 1's last state).
RolledPath join(RolledPath a, const RolledPath& b) {
  a.states.insert(a.states.end(), b.states.begin() + 1, b.states.end());
  a.primitives.insert(a.primitives.end(), b.primitives.begin(), b.primitives.end());
  return a;
}

RolledPath fromReference(const Tensegrity& t, const SearchResult& s) {
  RolledPath p;
  p.states = s.states;
  for (std::size_t i = 1; i < s.states.size(); ++i)
    p.primitives.push_back(toString(t.findRoll(s.states[i - 1].face, s.states[i].face)->kind));
  return p;
}

}  // namespace

/// The request's two flood fills of the ground, each built on first use (nullptr off the ground
/// or with geodesic_cell 0): `cover` for a centre keeping the inner radius + clearance from the
/// obstacles reaching the bounding radius (its free cells hold every valid centre: a bound),
/// `body` for a centre keeping the bounding radius + clearance (where the body fits whatever its
/// face and heading: the guide and the fallback's estimate).
class LegFields {
 public:
  LegFields(const world::World& w, const Tensegrity& t, double clearance, SurfaceId surface,
            double cell, const RollGoal& goal)
      : w_(w), t_(t), clearance_(clearance), cell_(surface == kGround ? cell : 0.0), goal_(goal) {}
  const GeodesicField* cover() { return get(innerRadius(t_), cell_, &cover_); }
  const GeodesicField* body() { return get(t_.boundingRadius(), cell_, &body_); }
  /// The body's geodesic path from `from` (the cover's when the body's does not connect); none
  /// when the straight segment keeps the body clear (sampled every 5 cm at the centre's height).
  std::vector<Vec2> guide(const Vec2& from, double z) {
    if (cell_ <= 0.0 || straightClear(from, z)) return {};
    // Cells twice as large as the fields': the guide need not be exact, and the A* is 4x cheaper.
    const GeodesicField coarse(w_, t_.boundingRadius() + clearance_, t_.boundingRadius(),
                               2.0 * cell_, goal_.xy, goal_.tolerance, t_.boundingRadius());
    std::vector<Vec2> path = coarse.searchPath(from);
    return path.empty() ? cover()->searchPath(from) : path;
  }

 private:
  bool straightClear(const Vec2& from, double z) const {
    const double need = t_.boundingRadius() + clearance_;
    const int n = static_cast<int>((goal_.xy - from).norm() / 0.05) + 1;
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = from + (goal_.xy - from) * (static_cast<double>(k) / n);
      if (w_.signedDistanceUpTo(Vec3(p.x(), p.y(), z), need) < need) return false;
    }
    return true;
  }
  /// A field keeping radius + clearance from the obstacles and `radius` from the bounds' sides.
  const GeodesicField* get(double radius, double cell, std::unique_ptr<GeodesicField>* f) {
    if (cell_ <= 0.0) return nullptr;
    if (*f == nullptr)
      *f = std::make_unique<GeodesicField>(w_, radius + clearance_, t_.boundingRadius(), cell,
                                           goal_.xy, goal_.tolerance, radius);
    return f->get();
  }
  const world::World& w_;
  const Tensegrity& t_;
  double clearance_, cell_;
  RollGoal goal_;
  std::unique_ptr<GeodesicField> cover_, body_;
};

/// The last resort (an addition to the paper): a weighted best-first search over single rolls
/// from the start into the goal, ordered by the flood fill's geodesic distance; then the shortcut.
bool RollingPlanner::fallback(const RollSpace& space, const PlanarState& start,
                              const RollGoal& goal, SurfaceId surface, LegFields* fields,
                              const Termination& termination, RollResult* r) const {
  const Impl& m = *impl_;
  if (m.settings.fallback_max_expansions <= 0 || termination.expired()) return false;
  const GeodesicField* cover = fields->cover();
  if (cover != nullptr && !cover->reaches(start.xy)) {
    r->enclosed_proven = true;
    return false;
  }
  RollingSettings coarse = m.settings;
  coarse.reference_resolution_m = m.settings.fallback_resolution_m;
  coarse.reference_resolution_deg = m.settings.fallback_resolution_deg;
  coarse.reference_max_expansions = m.settings.fallback_max_expansions;
  const SearchResult s =
      referenceSearch(space, m.bound, start, goal, coarse, termination,
                      {cover, std::max(1.0 + 1e-9, m.settings.fallback_weight), fields->body()});
  r->reference_expansions += s.expansions;
  r->fallback_used = true;
  if (!s.ok) return false;
  const ShortcutResult sc =
      shortcut(space, m.bound, fromReference(m.t, s), goal, m.settings, termination);
  r->reference_expansions += sc.expansions;
  finish(space, sc.path, surface, r);
  return true;
}

RollResult RollingPlanner::plan(const RollRequest& req, Rng& rng,
                                const Termination& termination) const {
  const Impl& m = *impl_;
  const RollingCollision collision(m.world, m.t, req.surface, m.spec.clearance);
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
  LegFields fields(m.world, m.t, m.spec.clearance, req.surface, m.settings.geodesic_cell, goal);
  if (m.settings.planner == RollingMethod::kReference) {
    const SearchResult s = referenceSearch(space, m.bound, start, goal, m.settings, termination,
                                           {fields.cover(), 1.0});
    if (!s.ok) {
      r = fail(s.exhausted ? "goal enclosed" : "no plan within the reference search's budget",
               s.stopped_by);
    } else {
      finish(space, fromReference(m.t, s), req.surface, &r);
      r.stopped_by = StopReason::kBudget;
    }
    r.reference_expansions = s.expansions;
    return r;
  }

  // Stage 1 aims at the region around the goal (the goal itself when any face will do).
  RollGoal region = goal;
  if (!goal.faces.empty()) {
    region.faces.clear();
    region.tolerance = std::max(goal.tolerance, m.settings.stage2_radius);
  }
  // Without a guide, the body's geodesic path (an addition to Alg. 7: the straight segment into a
  // city block's dead end starved SST).
  std::vector<Vec2> guide{start.xy};
  for (const Vec3& p : req.guide) guide.push_back(p.head<2>());
  if (req.guide.empty() && m.settings.geodesic_guide)
    for (const Vec2& p : fields.guide(start.xy, req.start.center.z())) guide.push_back(p);
  guide.push_back(goal.xy);
  const world::Surface* surf = m.world.surface(req.surface);
  const Aabb box = surf != nullptr ? surf->box : m.world.bounds();
  const SstResult s1 = sst(space, start, region, guide, box, m.settings, rng, termination);
  r.stage1_iterations = s1.iterations;
  if (!s1.ok) {
    // Fallback (an addition to the paper): windowed exact search along the guide, when there is
    // one (along the straight segment it costs ~100 ms per city leg and rarely helps).
    if (m.settings.guide_fallback_spacing > 0.0 && guide.size() > 2 &&
        s1.stopped_by == StopReason::kBudget) {
      const WindowedResult w = windowedSearch(
          space, m.bound, start, waypointsAlong(guide, m.settings.guide_fallback_spacing),
          m.settings.guide_fallback_radius, goal, m.settings, termination, 2);
      r.reference_expansions = w.expansions;
      if (w.ok) {
        finish(space, w.path, req.surface, &r);
        return r;
      }
    }
    if (s1.stopped_by == StopReason::kBudget &&
        fallback(space, start, goal, req.surface, &fields, termination, &r)) {
      r.stage1_iterations = s1.iterations;
      return r;
    }
    // The deadline may have run out during the fallbacks.
    RollResult f =
        fail("goal enclosed", termination.expired() ? termination.reason() : s1.stopped_by);
    f.stage1_iterations = s1.iterations;
    f.reference_expansions = r.reference_expansions;
    f.fallback_used = r.fallback_used;
    f.enclosed_proven = r.enclosed_proven;
    return f;
  }
  // Stage 2 from stage 1's cheapest ends, in order, until one reaches a required face.
  int stage2_iterations = 0;
  StopReason stopped = StopReason::kBudget;
  for (const RolledPath& p : s1.paths) {
    const TakeoffResult s2 =
        takeoffSearch(space, p.states.back(), goal, m.settings, rng, termination);
    stage2_iterations += s2.iterations;
    if (s2.ok) {
      const ShortcutResult sc =
          shortcut(space, m.bound, join(p, s2.path), goal, m.settings, termination);
      finish(space, sc.path, req.surface, &r);
      r.reference_expansions = sc.expansions;
      r.stage2_iterations = stage2_iterations;
      r.stopped_by = s1.stopped_by == StopReason::kNone ? StopReason::kBudget : s1.stopped_by;
      return r;
    }
    stopped = s2.stopped_by;
    if (stopped != StopReason::kBudget) break;
  }
  // Fallback when Alg. 10's randomized search finds nothing: a bounded best-first search from the
  // cheapest stage-1 end at a coarser merging resolution (documented in docs/rolling.md).
  if (stopped == StopReason::kBudget && !s1.paths.empty()) {
    RollingSettings coarse = m.settings;
    coarse.reference_resolution_m = 0.05;
    coarse.reference_resolution_deg = 5.0;
    coarse.reference_max_expansions = 10 * m.settings.stage2_iterations;
    const SearchResult s =
        referenceSearch(space, m.bound, s1.paths[0].states.back(), goal, coarse, termination);
    r.reference_expansions = s.expansions;
    if (s.ok) {
      const ShortcutResult sc = shortcut(space, m.bound, join(s1.paths[0], fromReference(m.t, s)),
                                         goal, m.settings, termination);
      finish(space, sc.path, req.surface, &r);
      r.reference_expansions += sc.expansions;
      r.stage1_iterations = s1.iterations;
      r.stage2_iterations = stage2_iterations;
      return r;
    }
    stopped = s.stopped_by == StopReason::kNone ? StopReason::kBudget : s.stopped_by;
  }
  if (stopped == StopReason::kBudget &&
      fallback(space, start, goal, req.surface, &fields, termination, &r)) {
    r.stage1_iterations = s1.iterations;
    r.stage2_iterations = stage2_iterations;
    return r;
  }
  RollResult f = fail("no takeoff face reachable in the region",
                      termination.expired() ? termination.reason() : stopped);
  f.stage1_iterations = s1.iterations;
  f.stage2_iterations = stage2_iterations;
  f.reference_expansions = r.reference_expansions;
  f.fallback_used = r.fallback_used;
  return f;
}

}  // namespace tensegrone::rolling
