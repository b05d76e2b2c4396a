#pragma once
// Scenario files (shared/spec/scenario.md, tensegrone-scenario/1): a strict reader that reports
// every fault of a file as `FILE:LINE:COLUMN: PATH: message`, and a writer whose output reads back
// the same.
#include <array>
#include <cstddef>
#include <string>

#include "tensegrone/core/scenario.hpp"

namespace tensegrone::io {

inline constexpr const char* kScenarioFormat = "tensegrone-scenario/1";
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{16} << 20;
inline constexpr double kMaxCoordinate = 1e5;

/// Reads and checks a scenario file (everything that is a property of the file alone; the faults
/// that need geometry are verify::checkScenario's). Fills sha256, base_dir and source.
/// @throws InputError with every fault found (a file over 16 MiB or unreadable: one fault).
Scenario readScenarioFile(const std::string& path);

/// Like readScenarioFile for text already in memory; `file_label` names it in faults, and relative
/// paths in it (robot.tensegrity.primitives) are resolved against `base_dir`.
Scenario parseScenario(const std::string& text, const std::string& file_label,
                       const std::string& base_dir = "");

/// The scenario as YAML, every field written out (defaults included), numbers in their shortest
/// form that reads back exactly. parseScenario(writeScenario(s)) gives s back.
std::string writeScenario(const Scenario& s);

/// The 20 faces of the six-bar's convex hull (shared/design/tensegrity.md), ascending triples.
const std::array<FaceNodes, 20>& hullFaces();
/// True when the triple (any order) is one of hullFaces().
bool isHullFace(const FaceNodes& f);

}  // namespace tensegrone::io
