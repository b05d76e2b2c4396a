// tensegrone gait SCENARIO -o GAIT.json: the cable command of every directed roll, found in
// simulation on flat ground (tensegrone-gait/1, docs/sim.md).
#include <iostream>

#include "command.hpp"
#include "scenario_loading.hpp"
#include "sim_inputs.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/io/physics_read.hpp"

namespace tensegrone::cli {
namespace {

struct GaitArgs {
  std::string scenario, output;
  std::uint64_t seed = 1;
};

int runGait(const GaitArgs& args) {
  refuseToOverwriteInputs({args.output}, {args.scenario});
  const Scenario sc = loadCheckedScenario(args.scenario).scenario;
  const GaitTable g = searchGait(sc, io::scenarioPhysics(sc), args.seed);
  io::writeFileAtomically(args.output, io::writeGaitJson(g));
  int verified = 0;
  for (const GaitRoll& r : g.rolls) verified += r.verified;
  std::cout << args.output << ": " << g.rolls.size() << " rolls, " << verified
            << " verified in simulation\n";
  return kExitOk;
}

const bool registered = registerCommand(
    {"gait", "Find the cable command of every roll in simulation (writes tensegrone-gait/1)",
     [](CLI::App& sub) {
       auto args = std::make_shared<GaitArgs>();
       sub.add_option("scenario", args->scenario, "Scenario file (its robot and robot.physics)")
           ->required();
       sub.add_option("-o,--output", args->output, "Gait file to write (tensegrone-gait/1)")
           ->required();
       sub.add_option("--seed", args->seed, "Seed of the search's candidate order (default 1)");
       return [args]() { return runGait(*args); };
     }});

}  // namespace
}  // namespace tensegrone::cli
