#pragma once
// A top-down SVG of a scenario, its roadmap and its plan (docs/viewer.md): for papers and
// the README.
#include <string>

#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/viz/drawing.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::viz {

struct SvgOptions {
  double width_px = 900.0;  ///< drawing width; the height follows the bounds' aspect
};

/// Obstacles (grey; rollable tops filled by label), the roadmap (edges, guards as circles, bridges
/// as diamonds), rolling footprints (takeoff red, other blue), flight paths with their control
/// points, the start and goal, and a legend. Every drawn item carries a `data-kind` attribute
/// (obstacle, top, roadmap-edge, guard, bridge, footprint, flight, control-point, start, goal) so
/// that tools and tests can count them. `plan` and `roadmap` may be null.
std::string svgTopDown(const Scenario& scenario, const world::World& world,
                       const RobotDrawing& robot, const Plan* plan, const RoadmapDrawing* roadmap,
                       const SvgOptions& options = {});

}  // namespace tensegrone::viz
