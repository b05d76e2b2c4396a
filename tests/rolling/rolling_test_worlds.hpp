#pragma once
// Obstacles for the rolling tests.
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::rolling::testing {

/// A cylinder standing on the ground at (x, y), `height` tall.
inline Obstacle cylinder(double x, double y, double r, double height = 2.0) {
  Obstacle o;
  o.type = ShapeType::kCylinder;
  o.center = Vec3(x, y, 0);
  o.radius = r;
  o.z_max = height;
  return o;
}

}  // namespace tensegrone::rolling::testing
