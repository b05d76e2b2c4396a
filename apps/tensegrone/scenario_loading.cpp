#include "scenario_loading.hpp"

#include <filesystem>
#include <system_error>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"

namespace tensegrone::cli {

CheckedScenario loadCheckedScenario(const std::string& path) {
  Scenario sc = io::readScenarioFile(path);
  const Stopwatch watch;
  world::World world(sc.world);
  const double world_ms = watch.ms();
  std::vector<Fault> faults = verify::checkScenario(sc, world);
  if (!faults.empty()) throw InputError(std::move(faults));
  return {std::move(sc), std::move(world), world_ms};
}

void refuseToOverwriteInputs(const std::vector<std::string>& outputs,
                             const std::vector<std::string>& inputs) {
  for (const std::string& out : outputs) {
    for (const std::string& in : inputs) {
      std::error_code ec;
      if (!out.empty() && !in.empty() && std::filesystem::equivalent(out, in, ec)) {
        throw InputError(out + ": is the input file " + in + "; refusing to overwrite an input");
      }
    }
  }
}

}  // namespace tensegrone::cli
