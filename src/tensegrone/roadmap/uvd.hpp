#pragma once
// Uniform visibility deformation (paper Alg. 4): two paths with the same ends are in one
// deformation class when every line between their corresponding points is free.
#include <functional>

#include "tensegrone/core/math.hpp"
#include "tensegrone/roadmap/visibility.hpp"

namespace tensegrone::roadmap {

/// The point at fraction s in [0, 1] of the polyline's arc length (its first point for a polyline
/// of zero length). @pre !polyline.empty()
Vec3 pointAtFraction(const Polyline& polyline, double s);

/// Alg. 4, lines 6-13: both paths normalized to [0, 1]; for t = 0, delta_t, ..., 1 the check line
/// from path1(t) to path2(t) is tested at t_c = 0, delta_c, ..., 1 with `free`. True when every
/// point is free. The same-type check (Alg. 4, line 2) is the caller's: it knows the labels.
/// @pre delta_t > 0, delta_c > 0, neither path empty
bool uvdDeformable(const Polyline& path1, const Polyline& path2,
                   const std::function<bool(const Vec3&)>& free, double delta_t, double delta_c);

}  // namespace tensegrone::roadmap
