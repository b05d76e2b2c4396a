#pragma once
// Exact geometry of one obstacle: signed distance, closest point, bounds, top footprint.
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::world {

/// Signed distance (negative inside) from p to the obstacle's boundary, and the closest boundary
/// point.
struct DistanceResult {
  double distance = 0.0;
  Vec3 closest = Vec3::Zero();
};

/// @pre o is valid (positive sizes, simple polygon of >= 3 vertices, z_min < z_max).
DistanceResult signedDistance(const Obstacle& o, const Vec3& p);

/// One obstacle prepared for many distance queries: its yaw's cos and sin and its z range are
/// computed once (signedDistance(Obstacle, p) recomputes them on every call).
class PreparedObstacle {
 public:
  /// @pre o is valid. Keeps a copy of o.
  explicit PreparedObstacle(const Obstacle& o);
  /// Same result as signedDistance(obstacle(), p).
  DistanceResult signedDistance(const Vec3& p) const;
  /// The signed distance alone, without the closest point: equal to signedDistance(p).distance.
  double distance(const Vec3& p) const;
  const Obstacle& obstacle() const { return o_; }
  /// cos and sin of a box's yaw (1 and 0 for the other shapes).
  double cosYaw() const { return c_; }
  double sinYaw() const { return s_; }
  /// The obstacle's vertical extent.
  double zBottom() const { return z0_; }
  double zTop() const { return z1_; }

 private:
  Obstacle o_;
  double c_ = 1.0, s_ = 0.0;  ///< cos and sin of a box's yaw
  double z0_ = 0.0, z1_ = 0.0;
};

/// Tight axis-aligned bounding box.
Aabb boundingBox(const Obstacle& o);

/// Height of the obstacle's flat top (box: centre.z + size.z/2; cylinder, prism: z_max; sphere:
/// none, NaN).
double topHeight(const Obstacle& o);

/// Signed distance in the plane from xy to the top's footprint outline (negative inside the
/// footprint). A sphere has no flat top: +infinity.
double footprintSignedDistance(const Obstacle& o, const Vec2& xy);

/// Area of the top's footprint (0 for a sphere).
double footprintArea(const Obstacle& o);

}  // namespace tensegrone::world
