#pragma once
// Reading a scenario for a command: the file's own rules (io) and the geometric ones (verify).
#include <string>
#include <vector>

#include "tensegrone/core/scenario.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::cli {

/// A scenario that passed both rules, with the world it was checked in: built once, the planner
/// and the verifier use it too.
struct CheckedScenario {
  Scenario scenario;
  world::World world;
  double world_ms = 0.0;  ///< what building the world took
};

/// @throws InputError with every fault of the file.
CheckedScenario loadCheckedScenario(const std::string& path);

/// An input file is never written (docs/guarantees.md): @throws InputError when an output names
/// an existing input file (empty paths are ignored).
void refuseToOverwriteInputs(const std::vector<std::string>& outputs,
                             const std::vector<std::string>& inputs);

}  // namespace tensegrone::cli
