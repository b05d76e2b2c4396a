#include "tensegrone/sim/observer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tensegrone::sim {

BodyObserver::BodyObserver(const Tensegrity& body, const world::World& world, double node_radius,
                           double epsilon)
    : body_(body), world_(world), radius_(node_radius), epsilon_(epsilon) {}

double BodyObserver::supportGap(const Vec3& node) const {
  const double ground = node.z() - world_.groundHeight();
  return std::min(ground, world_.signedDistanceUpTo(node, ground + radius_)) - radius_;
}

double faceYawDeg(const FaceNodes& face, const Nodes& nodes) {
  const Vec3 a = nodes[face[0]], b = nodes[face[1]], c = nodes[face[2]];
  // Circumcentre of the triangle in its own plane.
  const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
  const Vec3 cc = a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) /
                          (2.0 * n.squaredNorm());
  const int low = std::min({face[0], face[1], face[2]});
  const Vec3 d = nodes[low] - cc;
  return std::atan2(d.y(), d.x()) * 180.0 / M_PI;
}

double angleDiffDeg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  return std::abs(d);
}

MeasuredPose BodyObserver::measure(const Nodes& nodes, double t) const {
  MeasuredPose m;
  m.t = t;
  m.center = std::accumulate(nodes.begin(), nodes.end(), Vec3(Vec3::Zero())) / nodes.size();
  std::array<std::pair<double, int>, Tensegrity::kNodes> gap;
  for (int i = 0; i < Tensegrity::kNodes; ++i) gap[i] = {supportGap(nodes[i]), i};
  std::sort(gap.begin(), gap.end());
  if (gap[2].first > epsilon_) return m;
  FaceNodes f{gap[0].second, gap[1].second, gap[2].second};
  std::sort(f.begin(), f.end());
  if (body_.faceIndex(f) < 0) return m;
  m.face = f;
  m.face_known = true;
  m.yaw_deg = faceYawDeg(f, nodes);
  return m;
}

}  // namespace tensegrone::sim
