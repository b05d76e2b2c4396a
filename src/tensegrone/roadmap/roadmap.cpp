#include "tensegrone/roadmap/roadmap.hpp"

#include <algorithm>
#include <chrono>

#include "tensegrone/roadmap/guide_shortening.hpp"
#include "tensegrone/roadmap/mode_graph.hpp"
#include "tensegrone/roadmap/visibility.hpp"
#include "tensegrone/roadmap/visibility_roadmap.hpp"

namespace tensegrone::roadmap {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Robots with only one mode use only that mode's graph (issue 4).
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
  const auto t0 = std::chrono::steady_clock::now();
  const ModeVisibility visibility(world, query);
  Roadmap roadmap = buildVisibilityRoadmap(visibility, settings, rng, termination);
  const auto t1 = std::chrono::steady_clock::now();
  const auto line_free = [&](const Vec3& a, const Vec3& b) {
    return visibility.deformationLineFree(a, b, settings.uvd_delta_c);
  };
  for (GraphKind graph : graphsOf(query)) {
    auto paths =
        distinctGuidePaths(roadmap, graph, settings.k_paths, line_free, settings.uvd_delta_t);
    // Pulled tight before they are ranked: the ranking then follows the shortened costs.
    for (const GuidePath& p : paths) roadmap.guide_paths.push_back(shortenGuidePath(visibility, p));
  }
  std::stable_sort(roadmap.guide_paths.begin(), roadmap.guide_paths.end(),
                   [](const GuidePath& a, const GuidePath& b) { return a.cost < b.cost; });
  roadmap.search_ms = msSince(t1);
  roadmap.build_ms = msSince(t0);
  return roadmap;
}

}  // namespace tensegrone::roadmap
