#pragma once
// Random obstacles and worlds shared by the world tests.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tensegrone/core/random.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::world::testing {

inline Obstacle makeBox(Vec3 c, Vec3 size, double yaw_deg = 0.0, bool rollable = false) {
  Obstacle o;
  o.type = ShapeType::kBox;
  o.center = c;
  o.size = size;
  o.yaw_deg = yaw_deg;
  o.top_rollable = rollable;
  return o;
}

inline Obstacle makeCylinder(Vec2 c, double r, double z0, double z1, bool rollable = false) {
  Obstacle o;
  o.type = ShapeType::kCylinder;
  o.center = Vec3(c.x(), c.y(), 0.0);
  o.radius = r;
  o.z_min = z0;
  o.z_max = z1;
  o.top_rollable = rollable;
  return o;
}

inline Obstacle makeSphere(Vec3 c, double r) {
  Obstacle o;
  o.type = ShapeType::kSphere;
  o.center = c;
  o.radius = r;
  return o;
}

inline Obstacle makePrism(std::vector<Vec2> poly, double z0, double z1, bool rollable = false) {
  Obstacle o;
  o.type = ShapeType::kPrism;
  o.polygon = std::move(poly);
  o.z_min = z0;
  o.z_max = z1;
  o.top_rollable = rollable;
  return o;
}

/// A non-convex "L" (clockwise when `reversed`).
inline std::vector<Vec2> lShape(Vec2 at, bool reversed) {
  std::vector<Vec2> p{{0, 0}, {2, 0}, {2, 0.8}, {0.7, 0.8}, {0.7, 2}, {0, 2}};
  for (Vec2& v : p) v += at;
  if (reversed) std::reverse(p.begin(), p.end());
  return p;
}

/// One random obstacle of each kind in turn, centred near c with sizes about `scale`.
inline Obstacle randomObstacle(Rng& rng, int kind, const Vec3& c, double scale) {
  const double s = scale * rng.uniform(0.4, 1.0);
  switch (kind % 5) {
    case 0:
      return makeBox(c, Vec3(s, scale * rng.uniform(0.3, 1.0), 2.0 * s), rng.uniform(-180, 180));
    case 1:
      return makeCylinder(c.head<2>(), 0.5 * s, c.z() - s, c.z() + s);
    case 2:
      return makeSphere(c, 0.5 * s);
    case 3: {
      std::vector<Vec2> p;
      for (const Vec2& v : lShape(Vec2::Zero(), kind % 2 == 1))
        p.push_back(c.head<2>() + 0.5 * s * v);
      return makePrism(p, c.z() - s, c.z() + s);
    }
    default: {
      std::vector<Vec2> p;  // a convex pentagon, counter-clockwise
      for (int i = 0; i < 5; ++i) {
        const double a = 2.0 * kPi * i / 5.0;
        p.push_back(c.head<2>() + 0.5 * s * Vec2(std::cos(a), std::sin(a)));
      }
      return makePrism(p, c.z() - 0.5 * s, c.z() + s);
    }
  }
}

/// n random obstacles in [0, side]^2 x [0, 4].
inline WorldSpec randomWorld(std::uint64_t seed, int n, double side) {
  Rng rng(seed);
  WorldSpec spec;
  spec.bounds.min = Vec3::Zero();
  spec.bounds.max = Vec3(side, side, 4.0);
  for (int k = 0; k < n; ++k) {
    const Vec3 c(rng.uniform(0, side), rng.uniform(0, side), rng.uniform(1, 3));
    spec.obstacles.push_back(randomObstacle(rng, k, c, rng.uniform(0.5, 2.0)));
  }
  return spec;
}

}  // namespace tensegrone::world::testing
