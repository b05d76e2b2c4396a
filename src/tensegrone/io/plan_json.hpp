#pragma once
// The plan file, tensegrone-plan/1 (every field in docs/plan.md).
#include <string>

#include "tensegrone/core/plan.hpp"

namespace tensegrone::io {

inline constexpr const char* kPlanFormat = "tensegrone-plan/1";

/// The plan as JSON text (2-space indent, keys in the spec's order, a trailing newline).
std::string writePlanJson(const Plan& plan);

/// Reads a plan. @throws InputError naming `file_label`, the line and column of a syntax error, or
/// the path of a missing or ill-typed field (every such fault, not just the first).
Plan parsePlanJson(const std::string& text, const std::string& file_label);
Plan readPlanFile(const std::string& path);

}  // namespace tensegrone::io
