#pragma once
// Labeled uniform sampling (paper Alg. 1).
#include <utility>
#include <vector>

#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/roadmap/visibility.hpp"

namespace tensegrone::roadmap {

/// A configuration with the label of its feasible space: a surface id, or kAir.
struct LabeledSample {
  Vec3 position = Vec3::Zero();
  SurfaceId label = kAir;
};

class LabeledSampler {
 public:
  /// Keeps a reference to `visibility`. @pre theta_local > 0
  LabeledSampler(const ModeVisibility& visibility, double theta_local);

  /// One draw of Alg. 1: a uniform point in the bounds. For each rollable surface it lies within
  /// theta_local above, the point is projected onto that surface, moved by a uniform random offset
  /// in the plane (a disk of radius theta_local) and kept, labeled with the surface, when the robot
  /// can rest there. The point itself is kept, labeled air, when it is free in the air.
  /// Each surface thus receives samples at a uniform density over its feasible area (away from the
  /// bounds' edges), theta_local / volume per draw, and the air at 1 / volume per draw.
  /// For a robot that cannot fly the point's height is drawn only from the lowest surface's height
  /// to theta_local above the highest (the same density per surface, no draw wasted on the air).
  /// Appends 0, 1 or more samples to `out`.
  void draw(Rng& rng, std::vector<LabeledSample>& out) const;
  /// The same with the point's (x, y) drawn uniformly in `region` within the bounds (by rejection
  /// from the rectangle round the corridor's axis, its round ends and the bounds; after
  /// kRegionTries misses the draw gives nothing). A region of the whole world is the draw above,
  /// draw for draw.
  void draw(Rng& rng, std::vector<LabeledSample>& out, const RoadmapRegion& region) const;
  static constexpr int kRegionTries = 64;

 private:
  /// Alg. 1 from line 5 on, for the drawn point p.
  void label(Rng& rng, const Vec3& p, std::vector<LabeledSample>& out) const;
  /// The height range a draw covers.
  std::pair<double, double> heights() const;
  const ModeVisibility& visibility_;
  double theta_local_;
};

}  // namespace tensegrone::roadmap
