#include "tensegrone/aerial/detail/back_end.hpp"

#include <algorithm>

#include "tensegrone/core/bspline.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::aerial {
namespace {

Vec3 nearestOnPolyline(const Vec3& x, const std::vector<Vec3>& line) {
  Vec3 best = line.front();
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec3 ab = line[k + 1] - line[k];
    const double u =
        std::clamp((x - line[k]).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    const Vec3 c = line[k] + u * ab;
    if ((c - x).squaredNorm() < (best - x).squaredNorm()) best = c;
  }
  return best;
}

/// Anchors for the guided collision term (Fig. 10b): wherever the curve comes closer than d_min to
/// an obstacle (checked at control points and at quarter spans, with the exact shapes), the free
/// control points that shape it are pulled across the plane through the nearest point of the
/// collision-free A* path.
void addGuideAnchors(const world::World& world, const LegFrame& f, const std::vector<Vec3>& q,
                     double dt, int first, int last, const std::vector<Vec3>& astar, double d_min,
                     std::vector<GuideAnchor>& anchors) {
  const UniformBspline curve(q, dt, 3);
  const auto pull = [&](const Vec3& x, int lo, int hi) {
    if (world.signedDistanceUpTo(x, f.R + d_min) - f.R >= d_min) return;
    const Vec3 anchor = nearestOnPolyline(x, astar);
    if ((anchor - x).norm() < 1e-6) return;
    const Vec3 dir = (anchor - x).normalized();  // the plane lies half d_min beyond the A* path
    for (int i = std::max(lo, first); i <= std::min(hi, last); ++i)
      anchors.push_back({i, anchor + 0.5 * d_min * dir, dir});
  };
  for (int i = first; i <= last; ++i) pull(q[i], i, i);
  for (int span = 3; span < curve.size(); ++span)
    for (double u : {0.25, 0.5, 0.75}) pull(curve.evaluate((span - 3 + u) * dt), span - 3, span);
  std::stable_sort(anchors.begin(), anchors.end(),
                   [](const GuideAnchor& a, const GuideAnchor& b) { return a.index < b.index; });
}

/// How hard the back end tries: collision weight, wanted margin, guided anchor rounds.
struct Effort {
  double lambda_c;
  double d_min;
  int rounds;
};

PointCollisionCost boundaryCost(const LegFrame& f, double d_min) {
  return esdfCollisionCost([&f](const Vec3& q, Vec3* g) { return boundaryDistance(f, q, g); },
                           d_min);
}

PointCollisionCost sumOf(PointCollisionCost a, PointCollisionCost b) {
  return [a = std::move(a), b = std::move(b)](int i, const Vec3& q, Vec3* g) {
    return a(i, q, g) + b(i, q, g);
  };
}

/// eq. 11 minimized once with the chosen collision term (rounds of anchors for kGuided).
std::vector<Vec3> optimizeOnce(const BackEnd& be, std::vector<Vec3> q, int first, int last,
                               double dt, const Effort& e) {
  const double d_min = e.d_min;
  const OptimizerWeights w{be.settings.lambda_s, e.lambda_c, be.settings.lambda_d,
                           be.robot.limits.max_vel, be.robot.limits.max_acc};
  const int iters = be.settings.optimizer_iterations;
  if (be.field) {
    const DistanceField& field = be.field;
    const double R = be.frame.R;
    const PointCollisionCost c = sumOf(
        boundaryCost(be.frame, d_min),
        esdfCollisionCost([&field, R](const Vec3& p, Vec3* g) { return field(p, g) - R; }, d_min));
    return optimizeTrajectory(q, first, last, dt, w, c, iters, be.stop).control_points;
  }
  std::vector<GuideAnchor> anchors;
  for (int round = 0; round <= std::max(0, e.rounds); ++round) {
    const std::size_t before = anchors.size();
    if (round > 0)
      addGuideAnchors(be.world, be.frame, q, dt, first, last, be.astar_path, d_min, anchors);
    if (round > 0 && anchors.size() == before) break;
    const PointCollisionCost c = sumOf(boundaryCost(be.frame, d_min), guidedCollisionCost(anchors));
    q = optimizeTrajectory(q, first, last, dt, w, c, iters, be.stop).control_points;
  }
  return q;
}

/// Optimization, then time reallocation: dt grows by the limit ratio until per-axis |v| <= max_vel
/// and |a| <= max_acc (re-optimizing in between, at most time_reallocations times); the last
/// scaling is exact.
std::vector<Vec3> optimizeAndReallocate(const BackEnd& be, const std::vector<Vec3>& q0, int first,
                                        int last, double& dt, const Effort& e) {
  const AerialLimits& lim = be.robot.limits;
  std::vector<Vec3> q = optimizeOnce(be, q0, first, last, dt, e);
  for (int k = 0; k < be.settings.time_reallocations; ++k) {
    const double ratio = limitRatio(q, dt, lim.max_vel, lim.max_acc);
    if (ratio <= 1.05 || be.stop.expired()) break;
    dt *= ratio;
    q = optimizeOnce(be, q, first, last, dt, e);
  }
  const double ratio = limitRatio(q, dt, lim.max_vel, lim.max_acc);
  if (ratio > 1.0) dt *= ratio * (1.0 + 1e-9);
  return q;
}

}  // namespace

Trajectory backEnd(const BackEnd& be, const InitialControlPoints& init, int middle, double dt0) {
  const auto [first, last] = init.inner[middle];
  Trajectory t;
  Effort e{be.settings.lambda_c, be.settings.d_min, be.settings.guided_rounds};
  for (int attempt = 0; attempt < 3 && first <= last; ++attempt) {
    t.dt = dt0;
    t.q = optimizeAndReallocate(be, init.points, first, last, t.dt, e);
    t.check = checkFlight(be.world, be.frame, UniformBspline(t.q, t.dt, 3));
    if (t.check.ok || be.stop.expired()) return t;
    e.lambda_c *= 10.0;  // ESDF: a wider margin; guided: more anchor rounds
    if (be.field) e.d_min += be.settings.resolution;
    e.rounds *= 2;
  }
  t.q = init.points;
  t.dt = dt0;
  const double ratio = limitRatio(t.q, t.dt, be.robot.limits.max_vel, be.robot.limits.max_acc);
  if (ratio > 1.0) t.dt *= ratio * (1.0 + 1e-9);
  t.check = checkFlight(be.world, be.frame, UniformBspline(t.q, t.dt, 3));
  return t;
}

}  // namespace tensegrone::aerial
