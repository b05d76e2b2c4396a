#include "tensegrone/aerial/detail/leg_frame.hpp"

#include <algorithm>

#include "tensegrone/world/world.hpp"

namespace tensegrone::aerial {

LegFrame makeFrame(const world::World& world, const AerialRequest& req, const AerialRobot& robot,
                   const AerialSettings& s) {
  LegFrame f;
  f.r = robot.bounding_radius;
  f.R = robot.bounding_radius + robot.limits.clearance;
  f.ground = world.groundHeight();
  f.bounds = world.bounds();
  f.start = req.start;
  f.end = req.end;
  f.landing = !req.hover_goal;
  const double margin =
      std::max(s.resolution, 0.1);  // the climb top's voxel lies clear of the support
  f.start_corridor_z = req.start_support_z + f.R;
  f.end_corridor_z = req.end_support_z + f.R;
  f.climb_top =
      Vec3(req.start.x(), req.start.y(), std::max(req.start.z(), f.start_corridor_z + margin));
  f.descent_top =
      f.landing ? Vec3(req.end.x(), req.end.y(), std::max(req.end.z(), f.end_corridor_z + margin))
                : req.end;
  f.start_support = world.surfaceAt(Vec3(req.start.x(), req.start.y(), req.start_support_z), 1e-6);
  f.end_support = world.surfaceAt(Vec3(req.end.x(), req.end.y(), req.end_support_z), 1e-6);
  return f;
}

double boundaryDistance(const LegFrame& f, const Vec3& q, Vec3* grad) {
  double best = q.z() - f.ground - f.R;
  Vec3 g = Vec3::UnitZ();
  for (int a = 0; a < 3; ++a) {
    const double hi = f.bounds.max[a] - q[a] - f.r;
    if (hi < best) best = hi, g = -Vec3::Unit(a);
    const double lo = q[a] - f.bounds.min[a] - f.r;
    if (a < 2 && lo < best) best = lo, g = Vec3::Unit(a);
  }
  if (grad) *grad = g;
  return best;
}

}  // namespace tensegrone::aerial
