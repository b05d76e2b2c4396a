#pragma once
// The gait table file, tensegrone-gait/1 (docs/sim.md, "The gait file"): one cable command per
// directed roll, found in simulation on flat ground, with the provenance that made it.
#include <string>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::io {

inline constexpr const char* kGaitFormat = "tensegrone-gait/1";

/// The table as JSON text (1-space indent, keys in the documented order, a trailing newline).
std::string writeGaitJson(const GaitTable& gait);

/// Reads a table strictly. @throws InputError naming FILE:LINE:COL and the field of every fault
/// (syntax, duplicate key, unknown key, wrong type, a value out of range, a roll given twice).
GaitTable parseGaitJson(const std::string& text, const std::string& file_label);
GaitTable readGaitFile(const std::string& path);

/// The provenance hash of a robot: SHA-256 of its canonical text (the rod length, the open face's
/// apex angle and every resolved physics value, one `key: value` line each).
std::string robotPhysicsSha256(const RobotSpec& robot, const PhysicsSpec& physics);

}  // namespace tensegrone::io
