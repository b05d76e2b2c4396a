#pragma once
// The scenario reader's side of the `robot.physics` block (physics_read.hpp): reading it from the
// YAML tree, and the scenario's hash that leaves it out.
#include <string>

#include "tensegrone/io/detail/yaml_reader.hpp"
#include "tensegrone/io/detail/yaml_tree.hpp"
#include "tensegrone/io/physics_read.hpp"

namespace tensegrone::io {

/// Reads the block into `out` (strictly: unknown key, wrong type or a value out of range is a
/// fault at its mark).
void readPhysicsBlock(YamlReader& r, const YNode& n, PhysicsKeys& out);

/// The scenario file's hash: SHA-256 of its bytes with the lines of a block-style
/// `robot.physics` entry removed (its key line and every later line indented deeper, with the
/// blank and comment lines between them). A file without the block hashes as its plain bytes.
std::string scenarioSha256(const std::string& text, const YNode& root);

}  // namespace tensegrone::io
