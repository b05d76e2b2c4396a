#pragma once
// Obstacles for the rolling tests.
#include <utility>
#include <vector>

#include "tensegrone/core/scenario.hpp"
#include "tensegrone/rolling/roll_space.hpp"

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

/// Posts on open ground in a world from the origin to `max`.
inline WorldSpec postsWorld(const Vec3& max, std::vector<Obstacle> posts) {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), max};
  spec.obstacles = std::move(posts);
  return spec;
}

/// A 6 x 6 m world with a ring of four 1 m tall boxes around (3, 3) (inside: a 2 m square).
inline WorldSpec ringWorld() {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(6, 6, 3)};
  for (int i = 0; i < 4; ++i) {
    Obstacle o;
    o.type = ShapeType::kBox;
    o.center = Vec3(3 + (i == 0   ? 1.2
                         : i == 1 ? -1.2
                                  : 0),
                    3 + (i == 2   ? 1.2
                         : i == 3 ? -1.2
                                  : 0),
                    0.5);
    o.size = i < 2 ? Vec3(0.4, 2.8, 1) : Vec3(2.8, 0.4, 1);
    spec.obstacles.push_back(o);
  }
  return spec;
}

/// A 12 x 12 m world with a wall of posts along x = 6 and one gap around y = 9.2.
inline WorldSpec gapWorld() {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(12, 12, 4)};
  for (double y = 0.4; y < 12.0; y += 0.8)
    if (y < 8.2 || y > 10.2) spec.obstacles.push_back(cylinder(6.0, y, 0.4));
  return spec;
}

/// A 12 x 14 m world with a wall of posts along x = 6 and two 2.4 m gaps: y in 3.2..5.6 (on the
/// way from (3, 4) to (9, 4)) and y in 9.6..12.0 (a detour).
inline WorldSpec twoGapWorld() {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(12, 14, 4)};
  for (double y = 0.4; y < 14.0; y += 0.8)
    if ((y < 3.2 || y > 5.6) && (y < 9.6 || y > 12.0))
      spec.obstacles.push_back(cylinder(6.0, y, 0.4));
  return spec;
}

/// Fewest rolls to the goal over all sequences of at most max_depth rolls (-1 if none).
inline int exhaustive(const RollSpace& space, const PlanarState& s, const RollGoal& goal,
                      int max_depth) {
  std::vector<PlanarState> level{s};
  for (int d = 0; d <= max_depth; ++d) {
    for (const PlanarState& x : level)
      if (goal.reached(x)) return d;
    if (d == max_depth) break;
    std::vector<PlanarState> next;
    for (const PlanarState& x : level)
      for (const Neighbour& nb : space.tensegrity().neighbours(x.face)) {
        PlanarState y;
        if (space.step(x, nb.face, &y)) next.push_back(y);
      }
    level.swap(next);
  }
  return -1;
}

}  // namespace tensegrone::rolling::testing
