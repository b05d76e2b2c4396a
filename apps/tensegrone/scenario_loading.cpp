#include "scenario_loading.hpp"

#include <filesystem>
#include <system_error>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/occupancy_map.hpp"

namespace tensegrone::cli {

CheckedScenario loadCheckedScenario(const std::string& path) {
  Scenario sc = io::readScenarioFile(path);
  // The world is built only from sound shapes, once: the planner and the verifier use it too.
  if (std::vector<Fault> faults = verify::checkShapes(sc); !faults.empty()) {
    throw InputError(std::move(faults));
  }
  const Stopwatch watch;
  world::World world(sc.world);
  const double world_ms = watch.ms();
  std::vector<Fault> faults = verify::resolveMapTops(sc, world);
  if (!faults.empty()) throw InputError(std::move(faults));
  faults = verify::checkScenario(sc, world);
  if (!faults.empty()) throw InputError(std::move(faults));
  if (world.map() != nullptr) {  // the map's own error, on top of the robot's margins
    const double grow =
        world::mapClearanceGrowth(world.map()->resolution(), sc.world.map->range_noise_m);
    sc.robot.tensegrity.clearance += grow;
    sc.robot.aerial.clearance += grow;
  }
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
