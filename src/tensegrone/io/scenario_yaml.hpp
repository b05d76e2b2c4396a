#pragma once
// Scenario files (docs/scenario.md, tensegrone-scenario/1): a strict reader that reports
// every fault of a file as `FILE:LINE:COLUMN: PATH: message`, and a writer whose output reads back
// the same.
#include <cstddef>
#include <string>

#include "tensegrone/core/scenario.hpp"

namespace tensegrone::io {

inline constexpr const char* kScenarioFormat = "tensegrone-scenario/1";
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{16} << 20;
inline constexpr double kMaxCoordinate = 1e5;

/// Reads a scenario file and checks its syntax and types (the faults that need the body or the
/// world's geometry are verify::checkScenario's). Fills sha256, base_dir and source, and reads
/// the primitive library file it names (docs/primitives.md).
/// @throws InputError with every fault found (a file over 16 MiB or unreadable: one fault).
Scenario readScenarioFile(const std::string& path);

/// Like readScenarioFile for text already in memory; `file_label` names it in faults, and relative
/// paths in it (robot.tensegrity.primitives) are resolved against `base_dir`.
Scenario parseScenario(const std::string& text, const std::string& file_label,
                       const std::string& base_dir = "");

/// A YAML file holding only an `obstacles:` list in the scenario's syntax, each checked against
/// `bounds`. @throws InputError naming FILE:LINE:COL and the field of every fault.
std::vector<Obstacle> readObstacleFile(const std::string& path, const Aabb& bounds);

/// The scenario as YAML, every field written out (defaults included), numbers in their shortest
/// form that reads back exactly. parseScenario(writeScenario(s)) gives s back (a map top named
/// by its label comes back as `on: map`, named again by position).
std::string writeScenario(const Scenario& s);

}  // namespace tensegrone::io
