// Body clearance (docs/verify.md, "How clearance is checked"): the hull against the world.
#include <algorithm>
#include <cmath>

#include "tensegrone/verify/detail/plan_checker.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify::detail {

/// The hull of the nodes keeps the rolling clearance from every obstacle but its support and
/// stays in the bounds. Faces are checked by Lipschitz subdivision: the distance field changes by
/// at most the distance moved, so a triangle whose centroid is farther than clearance + its
/// radius is clear.
bool Checker::bodyClear(const Nodes& w, SurfaceId support, std::string* why) const {
  const Aabb& bounds = world_.bounds();
  for (const auto& p : w) {
    if ((p.array() < bounds.min.array() - opt_.tol_m).any() ||
        (p.array() > bounds.max.array() + opt_.tol_m).any()) {
      *why = "the body leaves the bounds";
      return false;
    }
  }
  const double c = sc_.robot.tensegrity.clearance;
  if (ballClear(w, support, c)) return true;
  for (const auto& f : hull_.faces) {
    if (!triangleClear(w[f[0]], w[f[1]], w[f[2]], support, c, 0)) {
      *why = "the body comes closer than the clearance " + fmt(c) + " m to an obstacle";
      return false;
    }
  }
  // An obstacle wholly inside the hull touches no face: test each nearby obstacle's point nearest
  // the body's centre.
  const Vec3 centre = meanOf(w);
  Aabb box{w[0], w[0]};
  for (const auto& p : w) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  world::Nearby near;
  world_.nearby(box, support, &near);
  for (std::size_t i = 0; i < near.shapes().size(); ++i) {
    const auto d = near.shapes()[i]->signedDistance(centre);
    if (d.distance < 0.0 || insideHull(w, d.closest)) {
      *why = near.name(i) + " is inside the body";
      return false;
    }
  }
  return true;
}

/// Exact shortcut: the hull lies in the ball about the nodes' mean reaching the farthest node,
/// so a ball clear by the clearance makes every face and every obstacle-inside test pass.
bool Checker::ballClear(const Nodes& w, SurfaceId support, double clearance) const {
  const Vec3 centre = meanOf(w);
  double radius = 0.0;
  for (const auto& p : w) radius = std::max(radius, (p - centre).norm());
  return world_.signedDistanceUpTo(centre, clearance + radius + 1.0, support) >= clearance + radius;
}

Vec3 Checker::meanOf(const Nodes& w) {
  Vec3 centre = Vec3::Zero();
  for (const auto& q : w) centre += q / 12.0;
  return centre;
}

bool Checker::insideHull(const Nodes& w, const Vec3& p) const {
  const Vec3 centre = meanOf(w);
  for (const auto& f : hull_.faces) {
    Vec3 n = (w[f[1]] - w[f[0]]).cross(w[f[2]] - w[f[0]]);
    if (n.dot(centre - w[f[0]]) > 0) n = -n;
    if (n.dot(p - w[f[0]]) > 0) return false;
  }
  return true;
}

bool Checker::triangleClear(const Vec3& a, const Vec3& b, const Vec3& c, SurfaceId support,
                            double clearance, int depth) const {
  const Vec3 g = (a + b + c) / 3.0;
  const double r = std::max({(a - g).norm(), (b - g).norm(), (c - g).norm()});
  const double d = world_.signedDistanceUpTo(g, clearance + r + 1.0, support);
  if (d >= clearance + r) return true;
  if (r <= opt_.clearance_tol_m || depth > 14) return d >= clearance - opt_.clearance_tol_m;
  const Vec3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
  return triangleClear(a, ab, ca, support, clearance, depth + 1) &&
         triangleClear(ab, b, bc, support, clearance, depth + 1) &&
         triangleClear(ca, bc, c, support, clearance, depth + 1) &&
         triangleClear(ab, bc, ca, support, clearance, depth + 1);
}

}  // namespace tensegrone::verify::detail
