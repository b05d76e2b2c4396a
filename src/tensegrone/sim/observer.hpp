#pragma once
// Measurement as a robot would make it (docs/sim.md, Measurement): from the 12 node positions only.
// The closed-loop executive reuses this with real sensing.
#include <functional>

#include "tensegrone/core/trace.hpp"
#include "tensegrone/sim/body.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::sim {

/// A node counts as on a support within this many rod lengths above its rest height (2 % of L:
/// above the cables' sag under the body's weight, far below any lifted node's height).
inline constexpr double kFaceEpsilon = 0.02;

class BodyObserver {
 public:
  /// `node_radius`: how far a node sits above a support it rests on (the rod's end cap);
  /// `epsilon`: how much further a node may be and still count as on the support.
  BodyObserver(const Tensegrity& body, const world::World& world, double node_radius,
               double epsilon);

  /// Centre = mean of the nodes; face = the three lowest nodes on a support when they form a hull
  /// face; yaw = direction from the face's circumcentre (projected) to its lowest-numbered node,
  /// counter-clockwise from +x, degrees (docs/scenario.md).
  MeasuredPose measure(const Nodes& nodes, double t) const;
  /// Clearance of a node from every support (ground and obstacles) minus node_radius.
  double supportGap(const Vec3& node) const;
  double epsilon() const { return epsilon_; }

 private:
  const Tensegrity& body_;
  const world::World& world_;
  double radius_;
  double epsilon_;
};

/// Yaw (degrees, (-180, 180]) of a resting face from its three world nodes, as the rigid model's
/// yawOf defines it: lowest-numbered node seen from the circumcentre.
double faceYawDeg(const FaceNodes& face, const Nodes& nodes);

/// Smallest absolute difference of two angles in degrees.
double angleDiffDeg(double a, double b);

}  // namespace tensegrone::sim
