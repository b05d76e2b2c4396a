// tensegrone view SCENARIO [PLAN.json] [--roadmap ROADMAP.json] [--trace TRACE.json [--run K]]
// -o view.html [--svg out.svg]
// [--esdf-z Z] Writes the self-contained HTML viewer (and optionally a top-down SVG) of a scenario,
// plan and roadmap.
#include <iostream>
#include <optional>

#include "command.hpp"
#include "scenario_loading.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/trace_json.hpp"
#include "tensegrone/viz/svg.hpp"
#include "tensegrone/viz/viewer.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::cli {
namespace {

struct ViewArgs {
  std::string scenario, plan, roadmap, html, svg, trace;
  double esdf_z = 0.0;
  int esdf_cells = 100;
  int run = 1;
};

int runView(const ViewArgs& a, bool esdf_z_given) {
  cli::refuseToOverwriteInputs({a.html, a.svg}, {a.scenario, a.plan, a.roadmap, a.trace});
  const Scenario scenario = io::readScenarioFile(a.scenario);
  const world::World world(scenario.world);
  const viz::RobotDrawing robot = viz::robotDrawing(scenario.robot.tensegrity);
  const std::string plan_text = a.plan.empty() ? "" : io::readFile(a.plan);
  const std::string roadmap_text = a.roadmap.empty() ? "" : io::readFile(a.roadmap);
  if (!a.html.empty()) {
    viz::ViewOptions options;
    if (esdf_z_given) options.esdf_z = a.esdf_z;
    options.esdf_cells = a.esdf_cells;
    const Trace trace = a.trace.empty() ? Trace{} : io::readTraceFile(a.trace);
    if (!a.trace.empty()) options.trace = &trace;
    options.run = a.run;
    options.trace_label = a.trace;
    io::writeFileAtomically(
        a.html, viz::viewerHtml(scenario, world, robot, plan_text, roadmap_text, options));
    std::cout << "wrote " << a.html << "\n";
  }
  if (!a.svg.empty()) {
    std::optional<Plan> plan;
    if (!plan_text.empty()) plan = io::parsePlanJson(plan_text, a.plan);
    const viz::RoadmapDrawing roadmap = viz::parseRoadmapDrawing(roadmap_text, a.roadmap);
    io::writeFileAtomically(a.svg, viz::svgTopDown(scenario, world, robot, plan ? &*plan : nullptr,
                                                   roadmap_text.empty() ? nullptr : &roadmap));
    std::cout << "wrote " << a.svg << "\n";
  }
  return kExitOk;
}

const bool registered = registerCommand(
    {"view",
     "write a self-contained HTML viewer (and a top-down SVG) of a scenario, plan and roadmap",
     [](CLI::App& sub) {
       auto a = std::make_shared<ViewArgs>();
       sub.add_option("scenario", a->scenario, "scenario YAML file")
           ->required()
           ->check(CLI::ExistingFile);
       sub.add_option("plan", a->plan, "plan JSON file (tensegrone-plan/1)")
           ->check(CLI::ExistingFile);
       sub.add_option("--roadmap", a->roadmap, "roadmap JSON file (tensegrone roadmap)")
           ->check(CLI::ExistingFile);
       sub.add_option("--trace", a->trace, "simulation trace to show beside the plan")
           ->check(CLI::ExistingFile);
       sub.add_option("--run", a->run, "the trace's run to show (default 1)")
           ->check(CLI::PositiveNumber);
       sub.add_option("-o,--output", a->html, "HTML page to write");
       sub.add_option("--svg", a->svg, "top-down SVG to write");
       auto* z = sub.add_option("--esdf-z", a->esdf_z,
                                "height of the ESDF slice (default: the flight's median)");
       sub.add_option("--esdf-cells", a->esdf_cells,
                      "ESDF voxels along the longer side (default 100)")
           ->check(CLI::Range(2, 2000));
       return [a, z]() -> int {
         if (a->html.empty() && a->svg.empty())
           throw InputError("view: nothing to write: give -o and/or --svg");
         return runView(*a, z->count() > 0);
       };
     }});

}  // namespace
}  // namespace tensegrone::cli
