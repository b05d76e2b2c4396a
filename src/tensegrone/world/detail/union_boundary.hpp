#pragma once
// Internal: distance to the boundary of a union of footprints (not part of the contract).
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::world::detail {

/// Distance from q to the boundary of the union of the footprints (boxes, cylinders, prisms): the
/// outline pieces no other footprint covers; seams between footprints closer than 2e-6 m are not
/// boundary. A disk of radius r at q lies in the union iff q does and this distance is >= r.
double distanceToUnionBoundary(const std::vector<const Obstacle*>& fps, const Vec2& q);

}  // namespace tensegrone::world::detail
