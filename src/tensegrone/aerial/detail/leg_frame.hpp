#pragma once
// What every stage of one flight leg needs to know about the body and the world (docs/aerial.md):
// the inflated radius, the bounds, the resting ends and the tops of the vertical climb and descent.
#include "tensegrone/aerial/aerial_planner.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/plan_format.hpp"

namespace tensegrone::aerial {

struct LegFrame {
  double r = 0.0;       ///< bounding radius
  double R = 0.0;       ///< bounding radius + clearance: the inflated radius
  double ground = 0.0;  ///< the ground plane's height
  Aabb bounds;
  Vec3 start, end;              ///< resting centres (end: hover point for a hover goal)
  Vec3 climb_top, descent_top;  ///< tops of the vertical climb and descent
  double start_corridor_z = 0.0, end_corridor_z = 0.0;
  SurfaceId start_support = kAir, end_support = kAir;
  bool landing = true;
};

LegFrame makeFrame(const world::World& world, const AerialRequest& req, const AerialRobot& robot,
                   const AerialSettings& s);

/// Configuration-space margin to the ground (inflated radius) and the bounds (the body stays
/// inside), with the gradient of the nearest one.
double boundaryDistance(const LegFrame& f, const Vec3& q, Vec3* grad);

}  // namespace tensegrone::aerial
