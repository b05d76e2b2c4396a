// tensegrone generate FAMILY --seed N -o FILE: writes one scenario of a suite of
// docs/suites.md (forest, city, wall, plateau, scale-10/100/1000), atomically.
#include <iostream>

#include "command.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/generate/generate.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"

namespace tensegrone::cli {
namespace {

struct GenerateArgs {
  std::string family;
  std::uint64_t seed = 1;
  std::string output;
};

int runGenerate(const GenerateArgs& a) {
  const generate::Generated g = generate::generateScenario(a.family, a.seed);
  verify::requireValidScenario(g.scenario);  // checked in code, as JointPlanner requires
  const std::string text = "# tensegrone generate " + a.family + " --seed " +
                           std::to_string(a.seed) + "\n# witness: " + g.witness.describe() + "\n" +
                           io::writeScenario(g.scenario);
  io::writeFileAtomically(a.output, text);
  std::cout << "wrote " << a.output << "\n";
  return kExitOk;
}

const bool registered = registerCommand(
    {"generate",
     "write a scenario of a benchmark suite (forest, city, wall, plateau, maze, scale-N, site)",
     [](CLI::App& sub) {
       auto a = std::make_shared<GenerateArgs>();
       sub.add_option("family", a->family,
                      "forest | city | wall | plateau | scale-10 | "
                      "scale-100 | scale-1000 | scale-10000 | site")
           ->required();
       sub.add_option("--seed", a->seed, "seed (the same seed gives the same bytes)");
       sub.add_option("-o,--output", a->output, "output file")->required();
       return [a]() { return runGenerate(*a); };
     }});

}  // namespace
}  // namespace tensegrone::cli
