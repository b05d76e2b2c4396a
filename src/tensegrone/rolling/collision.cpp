#include "tensegrone/rolling/collision.hpp"

#include <algorithm>
#include <limits>

#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

/// Face subdivision depth: a leaf triangle's radius is 1/16 of the face's (about 2 cm at L = 0.8
/// m).
constexpr int kMaxTriangleDepth = 4;
/// A swept interval is split until no body point moves more than this from its mid pose (m).
constexpr double kSweepResolution = 0.005;

double distanceToLine(const Vec3& p, const Vec3& a, const Vec3& b) {
  return (b - a).cross(p - a).norm() / (b - a).norm();
}

bool insideHull(const std::array<Vec3, 12>& w, const Vec3& centre, const Tensegrity& t,
                const Vec3& p) {
  for (const FaceNodes& f : t.faces()) {
    Vec3 n = (w[f[1]] - w[f[0]]).cross(w[f[2]] - w[f[0]]);
    if (n.dot(centre - w[f[0]]) > 0.0) n = -n;
    if (n.dot(p - w[f[0]]) > 0.0) return false;
  }
  return true;
}

}  // namespace

RollingCollision::RollingCollision(const world::World& world, const Tensegrity& tensegrity,
                                   SurfaceId surface, double clearance)
    : world_(world), t_(tensegrity), surface_(surface), clearance_(clearance) {
  const world::Surface* s = world.surface(surface);
  height_ = s != nullptr ? s->height : world.groundHeight();
}

bool RollingCollision::supported(const Pose& pose) const {
  const Mat3 r = pose.rotation.toRotationMatrix();
  for (int n : pose.face) {
    const Vec3 w = r * t_.nodesBody()[n] + pose.center;
    if (!world_.onSurface(surface_, w.head<2>())) return false;
  }
  return true;
}

// Lipschitz subdivision: the distance field changes by at most the distance moved, so a triangle
// whose centroid is farther than need + its radius is clear, and a centroid closer than the
// clearance is a body point in violation.
// Midpoint subdivision makes four copies of the triangle at half the scale, so a child's radius
// (largest centroid-vertex distance) is half its parent's.
// Once *unknown is set the check can no longer end clear, so only a violation still matters: a
// triangle whose centroid keeps clearance + its radius holds none, and is not subdivided. Every
// centroid closer than the clearance that the plain subdivision would reach lies in triangles
// this one subdivides too (their centroids are within their radius of it), so the verdicts are
// the same, with far fewer distance queries on rolls that graze an obstacle.
bool RollingCollision::triangleBlocked(const Vec3& a, const Vec3& b, const Vec3& c, double need,
                                       double r, int depth, bool* unknown) const {
  const Vec3 g = (a + b + c) / 3.0;
  const double d = near_.distance(g);
  if (d < clearance_) return true;
  if (*unknown) {
    if (d >= clearance_ + r) return false;
  } else {
    if (d >= need + r) return false;
    if (d < need) *unknown = true;  // g itself is too close for a clear verdict
  }
  if (depth >= kMaxTriangleDepth) {
    *unknown = true;
    return false;
  }
  const Vec3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
  const double half = 0.5 * r;
  return triangleBlocked(a, ab, ca, need, half, depth + 1, unknown) ||
         triangleBlocked(ab, b, bc, need, half, depth + 1, unknown) ||
         triangleBlocked(ca, bc, c, need, half, depth + 1, unknown) ||
         triangleBlocked(ab, bc, ca, need, half, depth + 1, unknown);
}

RollingCollision::Verdict RollingCollision::check(const std::array<Vec3, 12>& w, const Vec3& centre,
                                                  double extra) const {
  ++checks_;
  const Aabb& bounds = world_.bounds();
  bool unknown = false;
  const Aabb loose{bounds.min - Vec3(0, 0, 1e-9), bounds.max};  // contact nodes sit on the floor
  for (const Vec3& p : w) {
    if (!loose.contains(p)) return Verdict::kBlocked;
    // No node goes below the support mid-roll, so the floor of the bounds needs no margin.
    const bool margin = (p.head<2>().array() - extra >= bounds.min.head<2>().array()).all() &&
                        (p.array() + extra <= bounds.max.array()).all();
    unknown = unknown || !margin;
  }
  const double need = clearance_ + extra;
  const double reach = t_.boundingRadius();
  const double dc = world_.signedDistanceUpTo(centre, reach + need + 1e-9, surface_);
  if (dc >= reach + need) return unknown ? Verdict::kUnknown : Verdict::kClear;
  if (dc < clearance_) return Verdict::kBlocked;
  // Only the obstacles near the body matter: query them directly, not through the index.
  Aabb box{w[0], w[0]};
  for (const Vec3& p : w) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  const Aabb grown{box.min - Vec3::Constant(need), box.max + Vec3::Constant(need)};
  world_.nearby(grown, surface_, &near_);
  // A node closer than the clearance is a violation: found before any face is subdivided. A node
  // closer than `need` rules out a clear verdict.
  for (const Vec3& p : w)
    for (const world::PreparedObstacle* o : near_.shapes()) {
      const double d = o->distance(p);
      if (d < clearance_) return Verdict::kBlocked;
      unknown = unknown || d < need;
    }
  // Faces cover the edges (sphere tracing along an edge beside an obstacle would crawl).
  for (const FaceNodes& f : t_.faces()) {
    const Vec3 g = (w[f[0]] + w[f[1]] + w[f[2]]) / 3.0;
    const double r = std::max({(w[f[0]] - g).norm(), (w[f[1]] - g).norm(), (w[f[2]] - g).norm()});
    if (triangleBlocked(w[f[0]], w[f[1]], w[f[2]], need, r, 0, &unknown)) return Verdict::kBlocked;
  }
  // An obstacle wholly inside the hull touches no face: its point nearest the centre is inside.
  for (const world::PreparedObstacle* o : near_.shapes()) {
    const world::DistanceResult d = o->signedDistance(centre);
    if (d.distance < 0.0 || insideHull(w, centre, t_, d.closest)) return Verdict::kBlocked;
  }
  return unknown ? Verdict::kUnknown : Verdict::kClear;
}

bool RollingCollision::bodyClear(const Pose& pose) const {
  return check(t_.worldNodes(pose), pose.center, 0.0) == Verdict::kClear;
}

bool RollingCollision::bodyMayBeClear(const Pose& pose) const {
  return check(t_.worldNodes(pose), pose.center, 0.0) != Verdict::kBlocked;
}

bool RollingCollision::poseValid(const Pose& pose) const {
  return supported(pose) && bodyClear(pose);
}

// A body point at distance rho from the edge moves at most rho * angle when the body turns by
// `angle` about it, so every pose of the interval [f0, f1] lies within reach * angle * (f1 - f0) /
// 2 of the interval's mid pose: checking the mid pose with that much extra clearance covers the
// whole interval. Unknown intervals are halved until that bound falls below kSweepResolution.
bool RollingCollision::sweepClear(const Pose& pose, int to_face, double f0, double f1, double reach,
                                  double angle, const Pose* mid_pose) const {
  const double fm = 0.5 * (f0 + f1);
  const Pose mid = mid_pose != nullptr ? *mid_pose : t_.partialRoll(pose, to_face, fm);
  const double extra = reach * angle * (f1 - f0) / 2.0;
  const Verdict v = check(t_.worldNodes(mid), mid.center, extra);
  if (v != Verdict::kUnknown) return v == Verdict::kClear;
  if (extra <= kSweepResolution) return false;
  return sweepClear(pose, to_face, f0, fm, reach, angle) &&
         sweepClear(pose, to_face, fm, f1, reach, angle);
}

const RollingCollision::RollFigures& RollingCollision::figures(const Roll& r) const {
  const std::size_t i = static_cast<std::size_t>(&r - t_.rolls().data());
  if (figures_.empty()) figures_.resize(t_.rolls().size());
  RollFigures& f = figures_[i];
  if (!f.known) {
    const Vec3& a = t_.nodesBody()[r.edge[0]];
    const Vec3& b = t_.nodesBody()[r.edge[1]];
    for (const Vec3& p : t_.nodesBody()) f.reach = std::max(f.reach, distanceToLine(p, a, b));
    f.centre_move = distanceToLine(Vec3::Zero(), a, b) * r.tip_angle / 2.0;
    f.known = true;
  }
  return f;
}

bool RollingCollision::rollValid(const Pose& pose, int to_face) const {
  const int from = t_.faceIndex(pose.face);
  const Roll* r = t_.findRoll(from, to_face);
  if (r == nullptr) return false;
  const Pose end = t_.roll(pose, to_face);
  if (!supported(end)) return false;
  const RollFigures& fig = figures(*r);
  // Fast path: the centre moves on an arc of radius rho_c; every body point stays within the node
  // sphere of the current centre, so one distance query clears the whole roll when far from all.
  const Pose mid = t_.partialRoll(pose, to_face, 0.5);
  const double need = t_.boundingRadius() + clearance_ + fig.centre_move;
  const Aabb& bounds = world_.bounds();
  const bool in_bounds =
      (mid.center.head<2>().array() - need >= bounds.min.head<2>().array()).all() &&
      (mid.center.array() + need <= bounds.max.array()).all();
  if (in_bounds) {
    ++checks_;
    if (world_.signedDistanceUpTo(mid.center, need + 1e-9, surface_) >= need) return true;
  }
  // A blocked end pose rejects the roll before the sweep is subdivided toward it.
  if (check(t_.worldNodes(end), end.center, 0.0) == Verdict::kBlocked) return false;
  return sweepClear(pose, to_face, 0.0, 1.0, fig.reach, r->tip_angle, &mid);
}

}  // namespace tensegrone::rolling
