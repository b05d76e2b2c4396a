#include "tensegrone/roadmap/roadmap.hpp"

#include <algorithm>
#include <stdexcept>

#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/roadmap/mode_graph.hpp"
#include "tensegrone/roadmap/visibility.hpp"
#include "tensegrone/roadmap/visibility_roadmap.hpp"

namespace tensegrone::roadmap {
namespace {

// Robots with only one mode use only that mode's graph.
std::vector<GraphKind> graphsOf(const RoadmapQuery& query) {
  if (query.can_roll && query.can_fly)
    return {GraphKind::kJoint, GraphKind::kGround, GraphKind::kAir};
  if (query.can_roll) return {GraphKind::kGround};
  if (query.can_fly) return {GraphKind::kAir};
  return {};
}

}  // namespace

Roadmap buildRoadmap(const world::World& world, const RoadmapQuery& query,
                     const RoadmapSettings& settings, Rng& rng, const Termination& termination) {
  if (!(query.body_radius > 0.0))
    throw std::invalid_argument("roadmap query: body_radius must be the robot's (> 0)");
  const Stopwatch build;
  const ModeVisibility visibility(world, query);
  Roadmap roadmap = buildVisibilityRoadmap(visibility, settings, rng, termination);
  const Stopwatch search;
  const auto line_free = [&](const Vec3& a, const Vec3& b) {
    return visibility.deformationLineFree(a, b, settings.uvd_delta_c);
  };
  for (GraphKind graph : graphsOf(query)) {
    auto paths =
        distinctGuidePaths(roadmap, graph, settings.k_paths, line_free, settings.uvd_delta_t);
    roadmap.guide_paths.insert(roadmap.guide_paths.end(), paths.begin(), paths.end());
  }
  std::stable_sort(roadmap.guide_paths.begin(), roadmap.guide_paths.end(),
                   [](const GuidePath& a, const GuidePath& b) { return a.cost < b.cost; });
  roadmap.search_ms = search.ms();
  roadmap.build_ms = build.ms();
  return roadmap;
}

}  // namespace tensegrone::roadmap
