#pragma once
// The roadmap file, tensegrone-roadmap/1 (docs/roadmap.md documents every field).
#include <cstdint>
#include <string>

#include "tensegrone/core/guide_path.hpp"

namespace tensegrone::io {

inline constexpr const char* kRoadmapFormat = "tensegrone-roadmap/1";

/// The roadmap as JSON text (2-space indent, a trailing newline): guards and bridges (position,
/// label, kind), edges (mode, costs both ways, polyline), guide paths (legs, switch points, costs).
std::string writeRoadmapJson(const Roadmap& roadmap, const std::string& scenario_name,
                             std::uint64_t seed);

/// Writes writeRoadmapJson's text to `path` atomically (temporary file, then rename).
/// @throws InputError when it cannot be written.
void writeRoadmapFile(const std::string& path, const Roadmap& roadmap,
                      const std::string& scenario_name, std::uint64_t seed);

}  // namespace tensegrone::io
