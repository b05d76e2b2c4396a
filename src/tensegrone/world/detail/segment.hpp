#pragma once
// Internal: exact segment-versus-obstacle tests (not part of the contract), the per-obstacle half
// of World::segmentClear. A segment is a + t (b - a), t in [0, 1].
#include "tensegrone/core/math.hpp"
#include "tensegrone/world/shapes.hpp"

namespace tensegrone::world::detail {

/// How far below the clearance the cylinder's certified minimisation may stop (m): a segment whose
/// least distance to a cylinder lies in [clearance - kSegmentTolerance, clearance) may be called
/// clear. Boxes, spheres and prisms are exact (up to rounding).
constexpr double kSegmentTolerance = 1e-10;

/// The least squared distance from the segment to the axis-aligned box [lo, hi] (lo <= hi; a
/// zero-width side is allowed: a rectangle, an edge). Exact: the squared distance to a box is
/// piecewise quadratic in t, with pieces ending where a coordinate crosses a face's plane.
double segmentBoxDistanceSquared(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi);

/// True when the segment misses the box [lo, hi] grown by `margin` on every side (slab test):
/// then every point of it lies farther than `margin` from the box.
bool segmentMissesBox(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi, double margin);

/// True when every point of the segment lies at least `clearance` (>= 0) from the obstacle's
/// boundary and outside it; with clearance 0 a segment that touches the obstacle is not clear.
/// Exact for boxes (in the box's yawed frame), spheres and prisms (side faces as rectangles plus
/// the caps); cylinders within kSegmentTolerance (a certified 1-D minimisation: the signed
/// distance to a convex shape is convex along a segment).
bool segmentClearOf(const PreparedObstacle& o, const Vec3& a, const Vec3& b, double clearance);

}  // namespace tensegrone::world::detail
