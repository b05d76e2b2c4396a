#include "scenario_loading.hpp"

#include <filesystem>
#include <system_error>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"

namespace tensegrone::cli {

Scenario loadCheckedScenario(const std::string& path) {
  Scenario sc = io::readScenarioFile(path);
  verify::requireValidScenario(sc);
  return sc;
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
