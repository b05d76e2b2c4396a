#include "tensegrone/rolling/detail/stages.hpp"

#include <algorithm>
#include <cmath>

#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

/// Joins a path and its continuation (which starts at the path's last state).
RolledPath join(RolledPath a, const RolledPath& b) {
  a.states.insert(a.states.end(), b.states.begin() + 1, b.states.end());
  a.primitives.insert(a.primitives.end(), b.primitives.begin(), b.primitives.end());
  return a;
}

/// An exact search's states as a path, each roll labelled by its kind.
RolledPath fromReference(const Tensegrity& t, const SearchResult& s) {
  RolledPath p;
  p.states = s.states;
  for (std::size_t i = 1; i < s.states.size(); ++i)
    p.primitives.push_back(toString(t.findRoll(s.states[i - 1].face, s.states[i].face)->kind));
  return p;
}

StopReason budgetIfNone(StopReason s) { return s == StopReason::kNone ? StopReason::kBudget : s; }

}  // namespace

StageOptions stageOptions(const RollingSettings& s) {
  StageOptions o;
  o.reference = {s.reference_resolution_m, s.reference_resolution_deg, s.reference_max_expansions};
  o.geodesic_cell = s.geodesic_cell;
  o.geodesic_guide = s.geodesic_guide;
  o.stage2_radius = s.stage2_radius;
  o.stage1 = {s.sst_iterations, s.sst_refine_iterations,
              s.lead_t,         s.guide_radius,
              s.goal_bias,      s.delta_bn,
              s.delta_s,        s.delta_e,
              s.step_prop,      s.max_steps};
  const SearchOptions window{s.shortcut_resolution_m, s.shortcut_resolution_deg,
                             s.shortcut_max_expansions};
  o.guide_windows = {s.guide_fallback_spacing, s.guide_fallback_radius, 2, window};
  o.stage2 = {s.stage2_iterations, s.stage2_random, s.stage2_ellipse_slack};
  o.takeoff_fallback = {0.05, 5.0, 10 * s.stage2_iterations};
  o.last_resort = {std::max(1.0 + 1e-9, s.fallback_weight),
                   {s.fallback_resolution_m, s.fallback_resolution_deg, s.fallback_max_expansions}};
  o.shortcut = {s.shortcut_window, s.shortcut_radius, window};
  return o;
}

LegFields::LegFields(const world::World& w, const Tensegrity& t, double clearance,
                     SurfaceId surface, double cell, const RollGoal& goal, const Aabb* window)
    : w_(w), t_(t), clearance_(clearance), cell_(surface == kGround ? cell : 0.0), goal_(goal) {
  if (window != nullptr) window_ = *window;
}

LegFields::~LegFields() = default;

const GeodesicField* LegFields::cover() { return get(innerRadius(t_), &cover_); }

const GeodesicField* LegFields::body() { return get(t_.boundingRadius(), &body_); }

std::vector<Vec2> LegFields::guide(const Vec2& from, double z, bool strict) {
  if (cell_ <= 0.0 || straightClear(from, z)) return {};
  // Cells twice as large as the fields': the guide need not be exact, and the A* is 4x cheaper.
  // Strict: the radius grown by the half diagonal, so a free cell's centre keeps the body's.
  const double grow = strict ? std::sqrt(2.0) * cell_ : 0.0;
  const GeodesicField coarse(w_, t_.boundingRadius() + clearance_ + grow, t_.boundingRadius(),
                             2.0 * cell_, goal_.xy, goal_.tolerance, t_.boundingRadius(),
                             window_ ? &*window_ : nullptr);
  std::vector<Vec2> path = coarse.searchPath(from);
  return path.empty() ? cover()->searchPath(from) : path;
}

bool LegFields::straightClear(const Vec2& from, double z) const {
  const double need = t_.boundingRadius() + clearance_;
  const int n = static_cast<int>((goal_.xy - from).norm() / 0.05) + 1;
  for (int k = 0; k <= n; ++k) {
    const Vec2 p = from + (goal_.xy - from) * (static_cast<double>(k) / n);
    if (w_.signedDistanceUpTo(Vec3(p.x(), p.y(), z), need) < need) return false;
  }
  return true;
}

/// A field keeping radius + clearance from the obstacles and `radius` from the bounds' sides.
const GeodesicField* LegFields::get(double radius, std::unique_ptr<GeodesicField>* f) {
  if (cell_ <= 0.0) return nullptr;
  if (*f == nullptr)
    *f = std::make_unique<GeodesicField>(w_, radius + clearance_, t_.boundingRadius(), cell_,
                                         goal_.xy, goal_.tolerance, radius,
                                         window_ ? &*window_ : nullptr);
  return f->get();
}

RollGoal stage1Region(const RollGoal& goal, double stage2_radius) {
  RollGoal region = goal;
  if (!goal.faces.empty()) {
    region.faces.clear();
    region.tolerance = std::max(goal.tolerance, stage2_radius);
  }
  return region;
}

namespace {

double length(const std::vector<Vec2>& polyline) {
  double l = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) l += (polyline[i] - polyline[i - 1]).norm();
  return l;
}

}  // namespace

std::vector<Vec2> stage1Guide(const PlanarState& start, double start_z,
                              const std::vector<Vec3>& request_guide, const RollGoal& goal,
                              LegFields* fields, double detour_ratio) {
  std::vector<Vec2> guide{start.xy};
  for (const Vec3& p : request_guide) guide.push_back(p.head<2>());
  guide.push_back(goal.xy);
  if (fields == nullptr) return guide;
  // Without a guide, the body's geodesic path (an addition to Alg. 7: the straight segment into a
  // city block's dead end starved SST). With one that runs `detour_ratio` times longer than the
  // straight segment, that path too when it is shorter by that ratio: the roadmap's guides may all
  // go round the way a narrow street it never sampled cuts short, and shortening keeps their class.
  const double straight = (goal.xy - start.xy).norm();
  if (!request_guide.empty() && !(detour_ratio > 0.0 && length(guide) * detour_ratio > straight))
    return guide;
  std::vector<Vec2> geodesic{start.xy};
  for (const Vec2& p : fields->guide(start.xy, start_z, !request_guide.empty()))
    geodesic.push_back(p);
  geodesic.push_back(goal.xy);
  if (request_guide.empty() || length(geodesic) < detour_ratio * length(guide)) return geodesic;
  return guide;
}

StageOutcome guideWindows(const StageContext& c, const PlanarState& start,
                          const std::vector<Vec2>& guide, const GuideWindowOptions& o) {
  StageOutcome out;
  // Along the straight segment it costs ~100 ms per city leg and rarely helps.
  if (o.spacing <= 0.0 || guide.size() <= 2) return out;
  out.ran = true;
  const WindowedResult w = windowedSearch(c.space, c.bound, start, waypointsAlong(guide, o.spacing),
                                          o.radius, c.goal, o.search, c.termination, o.max_skips);
  out.expansions = w.expansions;
  out.ok = w.ok;
  if (w.ok) out.path = w.path;
  return out;
}

StageOutcome takeoffStage(const StageContext& c, const std::vector<RolledPath>& ends,
                          const TakeoffOptions& o, Rng& rng) {
  StageOutcome out;
  out.ran = true;
  for (const RolledPath& p : ends) {
    const TakeoffResult s2 = takeoffSearch(c.space, p.states.back(), c.goal, o, rng, c.termination);
    out.iterations += s2.iterations;
    if (s2.ok) {
      out.ok = true;
      out.path = join(p, s2.path);
      out.stopped_by = StopReason::kNone;
      return out;
    }
    out.stopped_by = s2.stopped_by;
    if (out.stopped_by != StopReason::kBudget) break;
  }
  return out;
}

StageOutcome takeoffFallback(const StageContext& c, const RolledPath& end, const SearchOptions& o) {
  StageOutcome out;
  out.ran = true;
  const SearchResult s =
      referenceSearch(c.space, c.bound, end.states.back(), c.goal, o, c.termination);
  out.expansions = s.expansions;
  out.stopped_by = budgetIfNone(s.stopped_by);
  out.exhausted = s.exhausted;
  if (s.ok) {
    out.ok = true;
    out.path = join(end, fromReference(c.space.tensegrity(), s));
  }
  return out;
}

StageOutcome lastResort(const StageContext& c, const PlanarState& start, LegFields* fields,
                        const LastResortOptions& o) {
  StageOutcome out;
  if (o.search.max_expansions <= 0 || c.termination.expired()) return out;
  const GeodesicField* cover = fields->cover();
  if (cover != nullptr && !cover->reaches(start.xy)) {
    out.enclosed = true;
    return out;
  }
  out.ran = true;
  const SearchResult s = referenceSearch(c.space, c.bound, start, c.goal, o.search, c.termination,
                                         {cover, o.weight, fields->body()});
  out.expansions = s.expansions;
  out.stopped_by = budgetIfNone(s.stopped_by);
  out.exhausted = s.exhausted;
  if (s.ok) {
    out.ok = true;
    out.path = fromReference(c.space.tensegrity(), s);
  }
  return out;
}

StageOutcome referenceStage(const StageContext& c, const PlanarState& start, LegFields* fields,
                            const SearchOptions& o) {
  StageOutcome out;
  out.ran = true;
  const SearchResult s =
      referenceSearch(c.space, c.bound, start, c.goal, o, c.termination, {fields->cover(), 1.0});
  out.expansions = s.expansions;
  out.stopped_by = s.stopped_by;
  out.exhausted = s.exhausted;
  if (s.ok) {
    out.ok = true;
    out.path = fromReference(c.space.tensegrity(), s);
  }
  return out;
}

void shortenPath(const StageContext& c, const ShortcutOptions& o, const ImproveOptions& improve,
                 StageOutcome* out) {
  const ShortcutResult sc = shortcut(c.space, c.bound, out->path, c.goal, o, c.termination);
  const ShortcutResult im =
      improveWorstStretch(c.space, c.bound, sc.path, c.goal, improve, o, c.termination);
  out->path = im.path;
  out->expansions += sc.expansions + im.expansions;
}

}  // namespace tensegrone::rolling
