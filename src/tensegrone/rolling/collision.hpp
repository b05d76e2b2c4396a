#pragma once
// The collision and support model for rolling (docs/rolling.md "Collision and support"): the body
// is the hull of the 12 nodes; it keeps `clearance` from every obstacle except its support, stays
// inside the bounds, and on a top its contact face's nodes stay in the top's footprint. Rolls are
// checked through their whole swept rotation, not only at the end poses.
#include <vector>

#include "tensegrone/core/pose.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {

class RollingCollision {
 public:
  /// @pre `surface` is a rollable surface of `world`; both objects outlive this one.
  RollingCollision(const world::World& world, const Tensegrity& tensegrity, SurfaceId surface,
                   double clearance);

  SurfaceId surface() const { return surface_; }
  double height() const { return height_; }

  /// The contact face's three nodes lie in the surface's footprint.
  bool supported(const Pose& pose) const;
  /// The resting body keeps the clearance and stays in the bounds.
  bool bodyClear(const Pose& pose) const;
  /// False only when some body point of this exact pose is closer than the clearance or outside
  /// the bounds: a sound "blocked" (where bodyClear is unsure, this says clear). For proofs of no
  /// plan (reachability.hpp).
  bool bodyMayBeClear(const Pose& pose) const;
  /// supported && bodyClear.
  bool poseValid(const Pose& pose) const;
  /// The exact roll from `pose` onto `to_face`: every intermediate rotation is clear, and the end
  /// pose is supported.
  bool rollValid(const Pose& pose, int to_face) const;
  /// How many body checks ran (for benchmarks). Not thread-safe: one instance per thread.
  long checks() const { return checks_; }

 private:
  enum class Verdict { kClear, kBlocked, kUnknown };
  /// Clear when every body point keeps clearance + extra; blocked when some body point (of this
  /// exact pose) is closer than the clearance; unknown in between.
  Verdict check(const std::array<Vec3, 12>& w, const Vec3& centre, double extra) const;
  /// Whether the triangle holds a point closer than the clearance (found by subdivision); sets
  /// *unknown when it cannot be proven to keep `need`.
  bool triangleBlocked(const Vec3& a, const Vec3& b, const Vec3& c, double need, double r,
                       int depth, bool* unknown) const;
  /// `mid_pose`: the pose at (f0 + f1) / 2 when the caller has it.
  bool sweepClear(const Pose& pose, int to_face, double f0, double f1, double reach, double angle,
                  const Pose* mid_pose = nullptr) const;
  /// Per roll of the body: the largest node distance from its edge, and how far the centre moves
  /// from the mid pose's (computed on first use).
  struct RollFigures {
    bool known = false;
    double reach = 0.0, centre_move = 0.0;
  };
  const RollFigures& figures(const Roll& r) const;

  const world::World& world_;
  const Tensegrity& t_;
  SurfaceId surface_;
  double height_ = 0.0;
  double clearance_ = 0.05;
  mutable long checks_ = 0;
  mutable world::Nearby near_;  ///< the obstacles near the body in this check
  mutable std::vector<RollFigures> figures_;
};

}  // namespace tensegrone::rolling
