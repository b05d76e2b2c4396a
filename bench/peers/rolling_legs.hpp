#pragma once
// Rolling legs for peer_rolling: forest- and city-like worlds and start/goal legs built from the
// seed exactly as bench/rolling.cpp builds them (same Rng streams), so the peers and bench_rolling
// plan the same legs. Forest = 40 x 40 x 5 m with 60 cylinders r 0.3-1.0 m; city = 40 x 40 x 8 m
// with 30 yawed boxes 1-8 m wide; the start rests on face (0,9,10), the goal is `leg_m` away, both
// at least 1 m from every obstacle.
#include <cmath>
#include <cstdint>

#include "tensegrone/core/random.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::bench {

inline WorldSpec rollingWorld(bool city, std::uint64_t seed) {
  Rng rng(seed, 77);
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(40, 40, city ? 8 : 5)};
  const int count = city ? 30 : 60;
  for (int i = 0; i < count; ++i) {
    Obstacle o;
    if (city) {
      o.type = ShapeType::kBox;
      o.size = Vec3(rng.uniform(1, 8), rng.uniform(1, 8), rng.uniform(0.5, 6));
      o.center = Vec3(rng.uniform(2, 38), rng.uniform(2, 38), o.size.z() / 2);
      o.yaw_deg = rng.uniform(0, 90);
    } else {
      o.type = ShapeType::kCylinder;
      o.radius = rng.uniform(0.3, 1.0);
      o.center = Vec3(rng.uniform(1, 39), rng.uniform(1, 39), 0);
      o.z_min = 0;
      o.z_max = 5;
    }
    spec.obstacles.push_back(o);
  }
  return spec;
}

struct RollingLeg {
  Pose start;
  Vec2 goal = Vec2::Zero();
};

/// A start and a goal `length` apart, drawn from Rng(seed, 5); false when 1000 draws found none.
inline bool rollingLeg(const world::World& w, const Tensegrity& t, double length,
                       std::uint64_t seed, RollingLeg* leg) {
  Rng rng(seed, 5);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec2 a(rng.uniform(2, 38), rng.uniform(2, 38));
    const double heading = rng.uniform(-kPi, kPi);
    const Vec2 b = a + length * Vec2(std::cos(heading), std::sin(heading));
    if ((b.array() < 2).any() || (b.array() > 38).any()) continue;
    if (w.signedDistance(Vec3(a.x(), a.y(), 0.3)) < 1.0 ||
        w.signedDistance(Vec3(b.x(), b.y(), 0.3)) < 1.0)
      continue;
    leg->start = t.restingPose(kGround, 0.0, {0, 9, 10}, a, rng.uniform(-kPi, kPi));
    leg->goal = b;
    return true;
  }
  return false;
}

}  // namespace tensegrone::bench
