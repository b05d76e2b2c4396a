#pragma once
// Small worlds for the roadmap tests, built in code (each drawn as ASCII art where it is used).
#include <vector>

#include "tensegrone/core/scenario.hpp"
#include "tensegrone/roadmap/roadmap.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::roadmap::testing {

inline Obstacle box(double cx, double cy, double sx, double sy, double height, bool rollable) {
  Obstacle o;
  o.type = ShapeType::kBox;
  o.center = Vec3(cx, cy, 0.5 * height);
  o.size = Vec3(sx, sy, height);
  o.top_rollable = rollable;
  return o;
}

inline Obstacle pillar(double cx, double cy, double radius, double height) {
  Obstacle o;
  o.type = ShapeType::kCylinder;
  o.center = Vec3(cx, cy, 0.0);
  o.radius = radius;
  o.z_min = 0.0;
  o.z_max = height;
  return o;
}

inline world::World makeWorld(const Vec3& max, std::vector<Obstacle> obstacles,
                              bool ground_rollable = true) {
  WorldSpec spec;
  spec.bounds.min = Vec3::Zero();
  spec.bounds.max = max;
  spec.ground_rollable = ground_rollable;
  spec.obstacles = std::move(obstacles);
  return world::World(std::move(spec));
}

/// The robot figures these tests were written for (L = 0.8, docs/tensegrity.md): bounding radius
/// 0.559 L (the equal-tension shape's; the default robot's is 0.552 L); the footprint and centre
/// height are the query's defaults.
inline RoadmapQuery makeQuery(const Vec2& start, const Vec2& goal) {
  RoadmapQuery q;
  q.body_radius = 0.447;
  q.start = Vec3(start.x(), start.y(), q.centre_height);
  q.goal = Vec3(goal.x(), goal.y(), q.centre_height);
  return q;
}

}  // namespace tensegrone::roadmap::testing
