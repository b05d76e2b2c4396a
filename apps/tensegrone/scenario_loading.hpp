#pragma once
// Reading a scenario for a command: the file's own rules (io) and the geometric ones (verify).
#include <string>

#include "tensegrone/core/scenario.hpp"

namespace tensegrone::cli {

/// @throws InputError with every fault of the file.
Scenario loadCheckedScenario(const std::string& path);

}  // namespace tensegrone::cli
