#pragma once
// A simulated range scanner (docs/maps.md): rays cast against the exact world from a few
// viewpoints, with range noise and dropout, seeded; the ground truth the map tests scan.
#include <cstdint>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone::world {

class World;

/// The scanner's pattern: rays on a grid of azimuth and elevation `step_deg` apart (a spinning
/// LiDAR's), so a surface at range r facing the sensor gets about 1 / (r * step_rad)^2 points per
/// m^2.
struct ScanSettings {
  std::vector<Vec3> viewpoints;
  double step_deg = 1.0;
  double min_elevation_deg = -90.0;
  double max_elevation_deg = 90.0;
  double max_range_m = 60.0;
  double range_noise_m = 0.02;  ///< standard deviation of a Gaussian error along the ray
  double dropout = 0.0;         ///< probability that a return is lost
  std::uint64_t seed = 1;
};

struct Scan {
  std::vector<Vec3> points;
  std::vector<int> viewpoint;  ///< per point: the index of the viewpoint that saw it
};

/// Casts every ray from every viewpoint against the world's obstacles and its ground plane (inside
/// the bounds' footprint); rays that leave the bounds or exceed the range return nothing.
/// Viewpoints inside an obstacle see nothing. Deterministic for a seed.
Scan simulateScan(const World& world, const ScanSettings& settings);

/// The first hit of the ray o + t d (|d| = 1) within [0, t_max], by sphere tracing on the exact
/// signed distance, or a negative value when it hits nothing.
double castRay(const World& world, const Vec3& o, const Vec3& d, double t_max);

}  // namespace tensegrone::world
