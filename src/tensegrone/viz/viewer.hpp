#pragma once
// The self-contained HTML viewer (docs/viewer.md; paper Fig. 9-13): one file that works offline
// from disk, with three.js bundled in, the scene computed here and the plan / roadmap JSON embedded
// as given.
#include <optional>
#include <string>

#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/trace.hpp"
#include "tensegrone/viz/drawing.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::viz {

struct ViewOptions {
  std::optional<double> esdf_z;       ///< height of the ESDF slice; default: defaultSliceHeight()
  int esdf_cells = 100;               ///< ESDF voxels along the bounds' longer horizontal side
  const Trace* trace = nullptr;       ///< a simulation trace drawn beside the plan (docs/viewer.md)
  int run = 1;                        ///< which of the trace's runs (1-based)
  std::string trace_label = "trace";  ///< the trace's file, for messages
};

/// The page: obstacles, surfaces by label, roadmap (guards, bridges, edges, the 2-D connectivity
/// panel), flight B-spline with control points, the ESDF slice, rolling footprints and the robot
/// animated along the plan. `plan_json` and `roadmap_json` may be empty (nothing of that kind
/// drawn).
/// With `options.trace`, its run `options.run` beside the plan (embedded as tg-trace).
/// @throws InputError when the plan or roadmap text is malformed (labels name them in messages)
/// or the trace has no such run;
/// std::runtime_error when the build carries no viewer bundle.
std::string viewerHtml(const Scenario& scenario, const world::World& world,
                       const RobotDrawing& robot, const std::string& plan_json,
                       const std::string& roadmap_json, const ViewOptions& options = {});

/// The scene description the page's script reads (format tensegrone-view/1, docs/viewer.md), as
/// JSON.
std::string sceneJson(const Scenario& scenario, const world::World& world,
                      const RobotDrawing& robot, double esdf_z, int esdf_cells);

/// Makes a JSON text safe inside an HTML <script> element: every '<' becomes \u003c (JSON allows
/// '<' only inside strings, so the value is unchanged).
std::string scriptSafeJson(const std::string& json);

}  // namespace tensegrone::viz
