#pragma once
// Checks of rolled paths shared by the stage tests: each roll re-derived from the library and
// re-checked by the collision model.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/detail/rolled_path.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling::testing {

/// A world and what the rolling searches step through in it, on the ground, with the geometric
/// library of the default robot.
struct Leg {
  explicit Leg(const WorldSpec& spec)
      : w(spec),
        lib(PrimitiveLibrary::fromSpec(t, ts)),
        collision(w, t, kGround, ts.clearance),
        space(t, lib, collision),
        bound(t, lib) {}
  PlanarState resting(const Vec2& xy, double yaw = 0.0, FaceNodes face = {0, 4, 8}) const {
    return planarState(t, t.restingPose(kGround, 0.0, face, xy, yaw));
  }
  /// The goal disc on the robot's takeoff faces.
  RollGoal onTakeoffFace(const Vec2& xy, double tolerance = 0.5) const {
    RollGoal g;
    g.xy = xy;
    g.tolerance = tolerance;
    for (const FaceNodes& f : t.takeoffFaces(ts)) g.faces.push_back(t.faceIndex(f));
    std::sort(g.faces.begin(), g.faces.end());
    return g;
  }
  const world::World w;
  const Tensegrity t{0.8, 45.0};
  const TensegritySpec ts;
  const PrimitiveLibrary lib;
  const RollingCollision collision;
  const RollSpace space;
  const RollBound bound;
};

/// A termination whose deadline has passed (a fake clock one second after it).
inline Termination expired() {
  using Clock = Termination::Clock;
  return Termination(Clock::time_point(),
                     [] { return Clock::time_point() + std::chrono::seconds(1); });
}

/// Every roll of `p` is the library's roll onto an adjacent face (same state to 1e-12), valid
/// (swept and supported), and labelled: by its roll kind (`kinds`), else by a primitive's name or
/// its kind (a primitive cut short).
inline void expectValidPath(const RollSpace& space, const RolledPath& p, bool kinds = true) {
  ASSERT_EQ(p.primitives.size() + 1, p.states.size());
  for (std::size_t i = 1; i < p.states.size(); ++i) {
    const PlanarState& a = p.states[i - 1];
    const Roll* r = space.tensegrity().findRoll(a.face, p.states[i].face);
    ASSERT_NE(r, nullptr) << i;
    const PlanarState exact = space.library().apply(a, p.states[i].face);
    EXPECT_LT((exact.xy - p.states[i].xy).norm(), 1e-12) << i;
    EXPECT_EQ(exact.yaw, p.states[i].yaw) << i;
    EXPECT_TRUE(space.collision().rollValid(space.pose(a), p.states[i].face)) << i;
    if (kinds) {
      EXPECT_EQ(p.primitives[i - 1], toString(r->kind)) << i;
    } else {
      const auto& prims = space.library().primitives();
      EXPECT_TRUE(p.primitives[i - 1] == toString(r->kind) ||
                  std::any_of(prims.begin(), prims.end(),
                              [&](const auto& q) { return q.name == p.primitives[i - 1]; }))
          << i << " " << p.primitives[i - 1];
    }
  }
}

}  // namespace tensegrone::rolling::testing
