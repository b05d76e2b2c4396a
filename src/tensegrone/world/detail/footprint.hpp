#pragma once
// Internal planar geometry shared by shapes.cpp, world.cpp and surfaces.cpp (not part of the
// contract). Every flat-topped obstacle (box with yaw, cylinder, prism) is a vertical extrusion of
// a planar footprint over a z range, so its exact 3-D distance combines the footprint's 2-D signed
// distance with the z interval's.
#include <utility>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/world/shapes.hpp"

namespace tensegrone::world::detail {

/// Signed distance in the plane (negative inside) and the closest outline point.
struct Planar {
  double distance = 0.0;
  Vec2 closest = Vec2::Zero();
};

/// cos and sin of a box's yaw, computed once per obstacle.
struct Rotation2 {
  double c = 1.0;
  double s = 0.0;
  static Rotation2 of(const Obstacle& o);
};

/// Bottom and top of the obstacle's vertical extent (sphere: centre.z -+ radius).
double zBottom(const Obstacle& o);
double zTop(const Obstacle& o);

/// Exact 2-D signed distance to a simple polygon (either orientation), even-odd inside test.
Planar polygonSignedDistance(const std::vector<Vec2>& polygon, const Vec2& q);
/// Footprint distance of a box, cylinder or prism. @pre o is not a sphere.
Planar footprintDistance(const Obstacle& o, const Rotation2& r, const Vec2& xy);
/// signedDistance with the yaw's trigonometry precomputed.
DistanceResult signedDistance(const Obstacle& o, const Rotation2& r, const Vec3& p);

/// The four corners of a box's footprint, counter-clockwise.
std::vector<Vec2> boxCorners(const Obstacle& o);
/// Appends the x intervals where the horizontal line at y crosses the footprint's interior.
void footprintRow(const Obstacle& o, double y, std::vector<std::pair<double, double>>& out);
/// The y range of a footprint.
std::pair<double, double> footprintYRange(const Obstacle& o);
/// Distance between two footprints (0 when they touch or overlap). @pre neither is a sphere.
double footprintGap(const Obstacle& a, const Obstacle& b);

}  // namespace tensegrone::world::detail
