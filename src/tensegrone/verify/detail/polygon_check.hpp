#pragma once
// Checks a prism's outline: a simple polygon (convex or not) with non-zero area.
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone::verify {

/// Empty when `poly` is a simple polygon with non-zero area; otherwise what is wrong with it.
std::string polygonProblem(const std::vector<Vec2>& poly);

}  // namespace tensegrone::verify
