#pragma once
// The visibility roadmap of guards and bridges (paper Alg. 2, 3 and 5).
#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/roadmap/visibility.hpp"

namespace tensegrone::roadmap {

/// Alg. 5: the start and goal become guards; then, for at most sampleBudget() draws of the
/// labeled sampler (Alg. 1) and while neither `termination` nor settings.max_time_s expires, each
/// sample that sees no guard of its own space within settings.visibility_radius becomes a guard
/// (Alg. 2), and one that sees two or more guards is offered as a bridge between its nearest
/// same-space guard and each other one (Alg. 3): it is kept unless an existing bridge of the same
/// label between the same two guards is in its deformation class (Alg. 4), in which case the
/// shorter of the two stays. Edges join each bridge to the guards it connects. Sampling also ends
/// (stopped_by StopReason::kStall) once the start and goal are connected, at least
/// settings.min_samples draws were made and the last settings.stall_draws draws added no guard and
/// joined no components. Returns nodes (0 start, 1 goal), edges with their links and costs in both
/// directions, the draws made (samples) and why sampling stopped; no guide paths. The draws allowed
/// in `bounds`: samples_per_m3 per cubic metre of the bounds (the draws are uniform in the bounds,
/// so this keeps the density of samples over every feasible space the same in any world), at least
/// min_samples, at most max_samples (the explicit cap N_max).
int sampleBudget(const RoadmapSettings& settings, const Aabb& bounds);
/// The same for a query region: its area within the bounds times the bounds' height.
int sampleBudget(const RoadmapSettings& settings, const Aabb& bounds, const RoadmapRegion& region);
/// A region's area within the bounds' rectangle (m^2; a corridor's counted on a lattice).
double regionArea(const Aabb& bounds, const RoadmapRegion& region);
constexpr int kAreaLattice = 128;

/// The corridor of the points within `margin` of the segment from start to goal (x, y); the whole
/// world when it covers the bounds' rectangle or margin is not > 0.
RoadmapRegion queryRegion(const Aabb& bounds, const RoadmapQuery& query, double margin);

/// The first region's margin: settings.region_margin_m when it is not 0 (< 0: the whole world);
/// at 0 (the default) kAutoRegionMargin when that corridor covers at most kAutoRegionShare of the
/// bounds' area (a trip local to its world), else the whole world.
double firstMargin(const RoadmapSettings& settings, const Aabb& bounds, const RoadmapQuery& query);
constexpr double kAutoRegionMargin = 20.0;
constexpr double kAutoRegionShare = 0.5;

/// Whether the stopping rule waits 4 M fruitless draws instead of M while the terrestrial
/// graph (roll links only) does not join start and goal: for a rolling robot whose start and goal
/// rest on one surface. Roll links never leave a surface, so between two surfaces the terrestrial
/// graph never joins them and a wait would last to the budget.
bool waitsForTerrestrialJoin(const world::World& world, const RoadmapQuery& query);

Roadmap buildVisibilityRoadmap(const ModeVisibility& visibility, const RoadmapSettings& settings,
                               Rng& rng, const Termination& termination);

}  // namespace tensegrone::roadmap
