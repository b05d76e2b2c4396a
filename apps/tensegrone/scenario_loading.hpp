#pragma once
// Reading a scenario for a command: the file's own rules (io) and the geometric ones (verify).
#include <string>
#include <vector>

#include "tensegrone/core/scenario.hpp"

namespace tensegrone::cli {

/// @throws InputError with every fault of the file.
Scenario loadCheckedScenario(const std::string& path);

/// An input file is never written (docs/guarantees.md): @throws InputError when an output names
/// an existing input file (empty paths are ignored).
void refuseToOverwriteInputs(const std::vector<std::string>& outputs,
                             const std::vector<std::string>& inputs);

}  // namespace tensegrone::cli
