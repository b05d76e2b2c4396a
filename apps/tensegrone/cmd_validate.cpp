// tensegrone validate FILE...: checks scenario files (io's syntax and types, then verify's rules of
// meaning); prints every fault to stderr as FILE:LINE:COLUMN: PATH: message; exit 0 or 2.
#include <iostream>

#include "command.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"

namespace tensegrone::cli {
namespace {

/// Every fault of one file: io's first; the rules of meaning only once its syntax and types hold.
std::vector<Fault> faultsOf(const std::string& path) {
  try {
    return verify::checkScenario(io::readScenarioFile(path));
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
