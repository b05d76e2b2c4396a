#include "tensegrone/aerial/detail/flight_check.hpp"

#include <algorithm>
#include <cmath>

#include "tensegrone/world/world.hpp"

namespace tensegrone::aerial {
namespace {

/// docs/plan.md's corridor: within 0.01 m of the resting centre horizontally; below the corridor
/// height the bounding sphere may touch only its support, above it the full clearance holds.
bool corridorPointOk(const world::World& world, const LegFrame& f, const Vec3& p, const Vec3& rest,
                     SurfaceId support, double corridor_z) {
  if ((p - rest).head<2>().norm() > plan_format::kClimbCorridorM) return false;
  if (p.z() >= corridor_z)
    return boundaryDistance(f, p, nullptr) >= -1e-9 &&
           world.signedDistanceUpTo(p, f.R + 1e-3) >= f.R - 1e-9;
  const bool ground_ok = support == kGround || p.z() - f.ground >= f.r;
  return ground_ok && world.signedDistanceUpTo(p, f.r + 1e-3, support) >= f.r;
}

}  // namespace

FlightCheck checkFlight(const world::World& world, const LegFrame& f, const UniformBspline& curve) {
  FlightCheck out;
  double vmax = 1e-9;
  const UniformBspline velocity = curve.derivative();
  for (const Vec3& d : velocity.controlPoints()) vmax = std::max(vmax, d.norm());
  const double T = curve.duration();
  const int steps = std::max(2, static_cast<int>(std::ceil(T * vmax / 0.02)));
  const double tol = 0.5 * vmax * T / steps;
  bool climbing = true;
  int descent_from = steps + 1;  // first sample of the final descent below the corridor height
  if (f.landing)
    while (descent_from > 0 &&
           curve.evaluate(T * (descent_from - 1) / steps).z() < f.end_corridor_z + tol)
      --descent_from;
  Vec3 prev = curve.evaluate(0.0);
  for (int k = 0; k <= steps && out.ok; ++k) {
    const Vec3 p = curve.evaluate(T * k / steps);
    out.length += (p - prev).norm();
    out.climb += std::max(0.0, p.z() - prev.z());
    prev = p;
    climbing = climbing && p.z() < f.start_corridor_z + tol;
    if (climbing) {
      out.ok = corridorPointOk(world, f, p, f.start, f.start_support, f.start_corridor_z);
      if (!out.ok) out.why = "take-off corridor violated";
    } else if (k >= descent_from) {
      out.ok = corridorPointOk(world, f, p, f.end, f.end_support, f.end_corridor_z);
      if (!out.ok) out.why = "landing corridor violated";
    } else {
      out.ok = boundaryDistance(f, p, nullptr) >= tol &&
               world.signedDistanceUpTo(p, f.R + tol + 1e-3) >= f.R + tol;
      if (!out.ok) out.why = "collision";
    }
  }
  return out;
}

}  // namespace tensegrone::aerial
