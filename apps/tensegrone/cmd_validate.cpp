// tensegrone validate FILE...: checks scenario files (io's file rules, then verify's geometric
// rules); prints every fault to stderr as FILE:LINE:COLUMN: PATH: message; exit 0 or 2.
#include <iostream>

#include "command.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::cli {
namespace {

/// Every fault of one file: io's first; the geometric rules only once the file itself is sound.
std::vector<Fault> faultsOf(const std::string& path) {
  try {
    const Scenario s = io::readScenarioFile(path);
    const world::World world(s.world);
    return verify::checkScenario(s, world);
  } catch (const InputError& e) {
    return e.faults();
  }
}

int runValidate(const std::vector<std::string>& files) {
  int code = kExitOk;
  for (const std::string& f : files) {
    const std::vector<Fault> faults = faultsOf(f);
    for (const Fault& fault : faults) std::cerr << fault.str() << '\n';
    if (faults.empty()) {
      std::cout << f << ": ok\n";
    } else {
      code = kExitBadInput;
    }
  }
  return code;
}

const bool registered = registerCommand(
    {"validate", "check scenario files; print every fault (exit 2 if any)", [](CLI::App& sub) {
       auto files = std::make_shared<std::vector<std::string>>();
       sub.add_option("files", *files, "scenario files")->required();
       return [files]() { return runValidate(*files); };
     }});

}  // namespace
}  // namespace tensegrone::cli
