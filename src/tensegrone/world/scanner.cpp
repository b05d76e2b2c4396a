#include "tensegrone/world/scanner.hpp"

#include <cmath>

#include "tensegrone/core/random.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::world {
namespace {

constexpr double kHitTolerance = 1e-6;  // m: a sphere-tracing step this short is a hit
constexpr int kMaxSteps = 4000;         // a grazing ray may creep along a wall: give up then

// Where the ray leaves the bounds (slab method); the ray's origin is inside.
double exitDistance(const Aabb& b, const Vec3& o, const Vec3& d) {
  double t = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 0) t = std::min(t, (b.max[a] - o[a]) / d[a]);
    if (d[a] < 0) t = std::min(t, (b.min[a] - o[a]) / d[a]);
  }
  return t;
}

}  // namespace

double castRay(const World& world, const Vec3& o, const Vec3& d, double t_max) {
  double t = 0.0;
  for (int step = 0; step < kMaxSteps && t <= t_max; ++step) {
    double s = world.signedDistanceUpTo(o + t * d, t_max - t + 1.0);
    if (s < kHitTolerance) return t;
    t += s;
  }
  return -1.0;
}

Scan simulateScan(const World& world, const ScanSettings& st) {
  Scan scan;
  const double pi = std::acos(-1.0), rad = pi / 180.0;
  const Aabb& b = world.bounds();
  for (std::size_t v = 0; v < st.viewpoints.size(); ++v) {
    const Vec3& o = st.viewpoints[v];
    if (!b.contains(o) || world.signedDistance(o) <= 0.0) continue;
    Rng rng(st.seed, v);
    int n_el = static_cast<int>(
                   std::floor((st.max_elevation_deg - st.min_elevation_deg) / st.step_deg + 1e-9)) +
               1;
    int n_az = static_cast<int>(std::lround(360.0 / st.step_deg));
    for (int ie = 0; ie < n_el; ++ie) {
      double el = (st.min_elevation_deg + ie * st.step_deg) * rad;
      for (int ia = 0; ia < n_az; ++ia) {
        double az = ia * st.step_deg * rad;
        Vec3 d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        // Every ray draws the same numbers whether it hits or not: a change in one ray moves no
        // other.
        double noise = rng.normal() * st.range_noise_m;
        bool lost = rng.uniform01() < st.dropout;
        double t_max = std::min(st.max_range_m, exitDistance(b, o, d));
        double t_ground = d.z() < 0 ? (world.groundHeight() - o.z()) / d.z() : -1.0;
        if (t_ground >= 0 && t_ground <= t_max) t_max = t_ground;  // the ground closes the ray
        double t = castRay(world, o, d, t_max);
        if (t < 0 && t_ground >= 0 && t_ground <= st.max_range_m && t_ground == t_max) t = t_ground;
        if (t < 0 || lost) continue;
        scan.points.push_back(o + (t + noise) * d);
        scan.viewpoint.push_back(static_cast<int>(v));
      }
    }
  }
  return scan;
}

}  // namespace tensegrone::world
