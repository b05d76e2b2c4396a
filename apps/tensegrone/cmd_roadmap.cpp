// tensegrone roadmap SCENARIO -o roadmap.json [--seed N] [--time-limit S]
// Builds the joint terrestrial-aerial roadmap of a scenario and writes it with its guide paths
// (docs/roadmap.md). Exit 0 when a guide path exists, 3 when none does (the file is still written).
#include <iostream>
#include <memory>

#include "command.hpp"
#include "scenario_loading.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/roadmap_json.hpp"
#include "tensegrone/planner/legs.hpp"
#include "tensegrone/roadmap/query.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::cli {
namespace {

struct RoadmapArgs {
  std::string scenario, output;
  std::uint64_t seed = 0;
  double time_limit_s = 0.0;
};

int runRoadmap(const RoadmapArgs& a, bool seed_given, bool time_given) {
  cli::refuseToOverwriteInputs({a.output}, {a.scenario});
  CheckedScenario checked = loadCheckedScenario(a.scenario);
  Scenario& scenario = checked.scenario;
  const world::World& world = checked.world;
  if (seed_given) scenario.planner.seed = a.seed;
  if (time_given) scenario.planner.time_limit_s = a.time_limit_s;
  Rng rng(scenario.planner.seed);
  const Termination termination = Termination::afterSeconds(scenario.planner.time_limit_s);
  const Roadmap r = roadmap::buildRoadmap(
      world,
      roadmap::queryOf(scenario, world,
                       planner::bodyFigures(Tensegrity(scenario.robot.tensegrity), scenario,
                                            scenario.start.face)),
      scenario.planner.roadmap, rng, termination);
  io::writeRoadmapFile(a.output, r, scenario.name, scenario.planner.seed);
  std::cout << "wrote " << a.output << ": " << r.nodes.size() << " nodes, " << r.edges.size()
            << " edges, " << r.guide_paths.size() << " guide paths, " << r.build_ms << " ms\n";
  if (r.guide_paths.empty()) {
    std::cerr << "tensegrone roadmap: no guide path from the start to the goal\n";
    return kExitNoPlan;
  }
  return kExitOk;
}

const bool registered = registerCommand(
    {"roadmap", "Build the joint terrestrial-aerial roadmap and guide paths of a scenario",
     [](CLI::App& sub) -> std::function<int()> {
       auto args = std::make_shared<RoadmapArgs>();
       sub.add_option("scenario", args->scenario, "Scenario file (tensegrone-scenario/1)")
           ->required();
       sub.add_option("-o,--output", args->output, "Roadmap JSON to write")->required();
       auto* seed = sub.add_option("--seed", args->seed, "Override planner.seed");
       auto* time = sub.add_option("--time-limit", args->time_limit_s,
                                   "Override planner.time_limit_s (seconds, safety net)");
       return
           [args, seed, time]() { return runRoadmap(*args, seed->count() > 0, time->count() > 0); };
     }});

}  // namespace
}  // namespace tensegrone::cli
