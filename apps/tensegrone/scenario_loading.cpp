#include "scenario_loading.hpp"

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::cli {

Scenario loadCheckedScenario(const std::string& path) {
  Scenario sc = io::readScenarioFile(path);
  const world::World world(sc.world);
  std::vector<Fault> faults = verify::checkScenario(sc, world);
  if (!faults.empty()) throw InputError(std::move(faults));
  return sc;
}

}  // namespace tensegrone::cli
