#include "tensegrone/planner/joint_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tensegrone/aerial/aerial_planner.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/planner/legs.hpp"
#include "tensegrone/roadmap/query.hpp"
#include "tensegrone/roadmap/roadmap.hpp"
#include "tensegrone/rolling/rolling_planner.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::planner {
namespace {

/// Why a run cut short by its Termination has no plan: the limit, then what was under way.
std::string stoppedReason(const Termination& termination, const PlanOutcome& out) {
  const std::string what =
      termination.reason() == StopReason::kDeadline ? "time limit reached" : "stop requested";
  if (out.roadmap.guide_paths.empty()) {
    return what + " while building the roadmap (" + std::to_string(out.roadmap.nodes.size()) +
           " nodes from " + std::to_string(out.roadmap.samples) + " samples, no guide path yet)";
  }
  return what + ": " + out.reason;
}

}  // namespace

struct JointPlanner::Impl {
  Scenario scenario;
  world::World world;
  Tensegrity geometry;
  rolling::RollingPlanner rolling;
  double world_ms = 0.0;

  Impl(const Scenario& s, const Stopwatch& watch)
      : scenario(s),
        world(s.world),
        geometry(s.robot.tensegrity),
        rolling(world, geometry, s.robot.tensegrity, s.planner.rolling,
                PrimitiveLibrary::fromSpec(geometry, s.robot.tensegrity)),
        world_ms(watch.ms()) {}

  /// timing.world: the caller's world build plus what this constructor sets up after it.
  Impl(const Scenario& s, world::World w, double ms, const Stopwatch& watch)
      : scenario(s),
        world(std::move(w)),
        geometry(s.robot.tensegrity),
        rolling(world, geometry, s.robot.tensegrity, s.planner.rolling,
                PrimitiveLibrary::fromSpec(geometry, s.robot.tensegrity)),
        world_ms(ms + watch.ms()) {}

  /// The roadmap's query, with body figures from the tensegrity model: surface nodes sit at the
  /// centre height of the face the robot rests on.
  roadmap::RoadmapQuery query(const Pose& start) const {
    return roadmap::queryOf(scenario, world, bodyFigures(geometry, scenario, start.face));
  }
};

/// One roadmap build: its sample budget scales with the volume of the bounds (RoadmapSettings
/// samples_per_m3), so a large world is covered without rebuilding (docs/roadmap.md).
Roadmap JointPlanner::roadmapWithGuidePaths(const Pose& start,
                                            const Termination& termination) const {
  const Scenario& sc = impl_->scenario;
  Rng rng(sc.planner.seed, 1);
  return roadmap::buildRoadmap(impl_->world, impl_->query(start), sc.planner.roadmap, rng,
                               termination);
}

JointPlanner::JointPlanner(const Scenario& scenario)
    : impl_(std::make_unique<Impl>(scenario, Stopwatch())) {}

JointPlanner::JointPlanner(const Scenario& scenario, world::World world, double world_ms)
    : impl_(std::make_unique<Impl>(scenario, std::move(world), world_ms, Stopwatch())) {}

JointPlanner::~JointPlanner() = default;

const world::World& JointPlanner::world() const { return impl_->world; }

namespace {

std::string attemptName(std::size_t g, const GuidePath& guide) {
  return "guide path " + std::to_string(g) + " (" + guide.graph + ", " +
         std::to_string(guide.legs.size()) + " legs)";
}

bool roadmapTimedOut(const Roadmap& r) { return r.stopped_by == StopReason::kDeadline; }

/// One number in a printf format, for the attempt and reason lines.
std::string formatted(const char* format, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string energyText(double e) { return formatted("%.2f", e); }

/// The order in which guide paths are followed: cheapest first (the roadmap's order), except that
/// with robot.energy.max_roll_s set, those whose estimated rolling time exceeds it go last
/// (docs/energy.md, Endurance): a long roll is then traded for the flights of a dearer guide path
/// without first spending the time limit on rolls that cannot fit. `deferred` marks them.
std::vector<std::size_t> guideOrder(const Scenario& sc, const PrimitiveLibrary& library,
                                    const std::vector<GuidePath>& guides,
                                    std::vector<bool>* deferred) {
  std::vector<std::size_t> order(guides.size());
  deferred->assign(guides.size(), false);
  for (std::size_t g = 0; g < guides.size(); ++g) order[g] = g;
  const double max_roll = sc.robot.energy.max_roll_s;
  if (!(max_roll > 0.0)) return order;
  for (std::size_t g = 0; g < guides.size(); ++g)
    (*deferred)[g] = estimatedRollingTime(library, sc, guides[g]) > max_roll;
  std::stable_partition(order.begin(), order.end(), [&](std::size_t g) { return !(*deferred)[g]; });
  return order;
}

/// Whether two guide paths would be followed alike: the same legs (mode, surface, polyline). The
/// joint graph's cheapest path often only rolls and is then the ground graph's cheapest too.
bool sameLegs(const GuidePath& a, const GuidePath& b) {
  if (a.legs.size() != b.legs.size()) return false;
  for (std::size_t i = 0; i < a.legs.size(); ++i)
    if (a.legs[i].mode != b.legs[i].mode || a.legs[i].surface != b.legs[i].surface ||
        a.legs[i].polyline != b.legs[i].polyline)
      return false;
  return true;
}

}  // namespace

/// Anytime search over the guide paths (cheapest roadmap cost first): the first plan found, then
/// further guide paths while the Termination allows, planner.improve_attempts is not spent and the
/// next guide path's roadmap cost lies below the best plan's energy; the cheapest plan wins. The
/// roadmap cost prices the guide path with the plan's energy model, so the rule skips the guide
/// paths unlikely to pay (a heuristic: a followed leg may cost less than its guide, e.g. a flight
/// shortened by the optimizer).
PlanOutcome JointPlanner::plan(const Termination& termination) const {
  const Stopwatch watch;
  const Scenario& sc = impl_->scenario;
  PlanOutcome out;
  LegContext ctx{sc, impl_->world, impl_->geometry, impl_->rolling, termination};
  const Pose start = startPose(ctx);

  const Stopwatch roadmap_watch;
  out.roadmap = roadmapWithGuidePaths(start, termination);
  const double roadmap_ms = roadmap_watch.ms();
  ctx.leg_margin = legRegionMargin(sc, out.roadmap);

  PlanTiming timing;
  timing.world = impl_->world_ms;
  timing.roadmap = roadmap_ms;
  std::vector<std::string> attempts;
  std::string endurance;       // the first attempt that failed on max_roll_s or max_flight_s
  bool other_failure = false;  // an attempt failed for another reason
  int further = 0;             // guide paths tried after the first plan
  std::vector<bool> deferred;
  const std::vector<std::size_t> order =
      guideOrder(sc, impl_->rolling.library(), out.roadmap.guide_paths, &deferred);
  std::vector<std::size_t> followed;
  for (const std::size_t g : order) {
    const GuidePath& guide = out.roadmap.guide_paths[g];
    // A path with the legs of one already followed adds only another seed: skipped.
    const auto twin = std::find_if(followed.begin(), followed.end(), [&](std::size_t f) {
      return sameLegs(out.roadmap.guide_paths[f], guide);
    });
    if (twin != followed.end()) {
      attempts.push_back("skipped guide path " + std::to_string(g) + ": the legs of guide path " +
                         std::to_string(*twin));
      continue;
    }
    followed.push_back(g);
    if (out.solved() && deferred[g]) {
      attempts.push_back("stopped before guide path " + std::to_string(g) +
                         ": its estimated rolling exceeds max_roll_s");
      break;
    }
    if (out.solved() && !worthTrying(guide, out.plan.cost.energy, further, g, attempts)) break;
    if (termination.expired()) {
      attempts.push_back("time limit reached before guide path " + std::to_string(g));
      break;
    }
    if (out.solved()) ++further;
    Rng rng(sc.planner.seed, 100 + g);
    Attempt attempt = followGuidePath(ctx, guide, start, rng);
    timing.rolling += attempt.rolling_ms;
    timing.aerial += attempt.aerial_ms;
    if (!attempt.ok) {
      attempts.push_back(attemptName(g, guide) + ": " + attempt.reason);
      if (attempt.over_endurance && endurance.empty()) endurance = attempts.back();
      other_failure = other_failure || !attempt.over_endurance;
      continue;
    }
    Plan plan = assemblePlan(ctx, std::move(attempt), guide);
    const bool better = !out.solved() || plan.cost.energy < out.plan.cost.energy;
    attempts.push_back(attemptName(g, guide) + ": plan with energy " +
                       energyText(plan.cost.energy) + (better ? ", the best so far" : ""));
    if (better) out.plan = std::move(plan);
    out.status = PlannerStatus::kExactSolution;
  }
  timing.total = impl_->world_ms + watch.ms();
  if (!out.solved()) {
    out.reason = out.roadmap.guide_paths.empty()
                     ? noGuidePathReason(ctx, out.roadmap)
                     : "no guide path could be followed: " + attempts.back();
    if (!endurance.empty() && !other_failure) {  // the endurance alone stood in the way
      out.reason =
          "no plan within the robot's endurance (max_roll_s " +
          (sc.robot.energy.max_roll_s > 0.0 ? formatted("%g", sc.robot.energy.max_roll_s) + " s"
                                            : std::string("not set")) +
          ", max_flight_s " + formatted("%g", sc.robot.aerial.max_flight_s) + " s): " + endurance;
    }
    if (termination.reason() != StopReason::kNone) {
      out.status = PlannerStatus::kTimeout;
      out.reason = stoppedReason(termination, out);
    } else if (roadmapTimedOut(out.roadmap) && out.roadmap.guide_paths.empty()) {
      out.status = PlannerStatus::kTimeout;
      out.reason = "the roadmap's time budget (planner.roadmap.max_time_s = " +
                   formatted("%g", sc.planner.roadmap.max_time_s) +
                   " s) ran out with no guide path (" + std::to_string(out.roadmap.nodes.size()) +
                   " nodes from " + std::to_string(out.roadmap.samples) + " samples)";
    }
    if (out.roadmap.guide_paths.empty()) attempts.push_back(out.reason);
  }
  out.plan.attempts = attempts;
  out.plan.timing = timing;
  // The roadmap's own max_time_s is a wall-clock limit too: a roadmap it cut short depends on the
  // machine's speed, so the plan is not a "budget" (byte-identical) one.
  const bool timed_out = termination.reason() != StopReason::kNone || roadmapTimedOut(out.roadmap);
  out.plan.stopped_by = timed_out ? StopReason::kDeadline : StopReason::kBudget;
  return out;
}

/// Whether a guide path may still beat the best plan (see plan()); records why not.
bool JointPlanner::worthTrying(const GuidePath& guide, double best_energy, int further,
                               std::size_t g, std::vector<std::string>& attempts) const {
  const int allowed = impl_->scenario.planner.improve_attempts;
  if (further >= allowed) {
    attempts.push_back("stopped before guide path " + std::to_string(g) + ": " +
                       std::to_string(allowed) + " further guide paths tried (improve_attempts)");
    return false;
  }
  if (guide.cost >= best_energy) {
    attempts.push_back("stopped before guide path " + std::to_string(g) + ": its roadmap cost " +
                       energyText(guide.cost) + " is not below the best plan's energy " +
                       energyText(best_energy));
    return false;
  }
  return true;
}

}  // namespace tensegrone::planner
