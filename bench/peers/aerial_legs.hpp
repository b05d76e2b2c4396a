#pragma once
// Flight legs of 10, 20 and 40 m in city worlds (docs/benchmarks.md "## Aerial": 40 x 40 x 8 m, 30
// boxes 1-8 m wide and 0.5-6 m tall), shared by bench_aerial and peer_aerial_ompl so both measure
// the same legs.
#include <cmath>

#include "tensegrone/aerial/aerial_planner.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::bench {

inline constexpr double kRestHeight = 0.4241 * 0.8;  // centre height on a closed face, rod 0.8 m
inline const aerial::AerialRobot kAerialRobot{AerialLimits{2.0, 2.0, 0.2, 180.0}, 0.559 * 0.8};

inline WorldSpec cityWorld(Rng& rng) {
  WorldSpec w;
  w.bounds = Aabb{Vec3(0, 0, 0), Vec3(40, 40, 8)};
  for (int i = 0; i < 30; ++i) {
    Obstacle o;
    o.type = ShapeType::kBox;
    const double h = rng.uniform(0.5, 6.0);
    o.center = Vec3(rng.uniform(3, 37), rng.uniform(3, 37), h / 2);
    o.size = Vec3(rng.uniform(1, 8), rng.uniform(1, 8), h);
    o.yaw_deg = rng.uniform(0, 90);
    o.top_rollable = true;
    w.obstacles.push_back(o);
  }
  return w;
}

inline bool restClear(const world::World& w, const Vec3& p) {
  const double R = kAerialRobot.bounding_radius + kAerialRobot.limits.clearance;
  for (double dz = 0; dz <= 1.5; dz += 0.1)
    if (w.signedDistance(p + Vec3(0, 0, dz)) < R + 0.3) return false;
  return true;
}

/// A ground-to-ground leg of the given straight-line length; false when none was found.
inline bool cityLeg(Rng& rng, const world::World& w, double length, aerial::AerialRequest& req) {
  for (int tries = 0; tries < 2000; ++tries) {
    const Vec3 s(rng.uniform(1.5, 38.5), rng.uniform(1.5, 38.5), kRestHeight);
    const double a = rng.uniform(0, 2 * kPi);
    const Vec3 e = s + length * Vec3(std::cos(a), std::sin(a), 0);
    if (e.x() < 1.5 || e.y() < 1.5 || e.x() > 38.5 || e.y() > 38.5) continue;
    if (!restClear(w, s) || !restClear(w, e)) continue;
    req = aerial::AerialRequest{};
    req.start = s;
    req.end = e;
    return true;
  }
  return false;
}

}  // namespace tensegrone::bench
