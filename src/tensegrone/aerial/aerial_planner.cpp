#include "tensegrone/aerial/aerial_planner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "tensegrone/aerial/bresenham.hpp"
#include "tensegrone/aerial/guided_astar.hpp"
#include "tensegrone/aerial/time_allocation.hpp"
#include "tensegrone/aerial/trajectory_optimizer.hpp"
#include "tensegrone/core/bspline.hpp"
#include "tensegrone/core/plan_format.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/world/esdf.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::aerial {
namespace {

/// Above this many voxels (~70 ms to build) a leg's ESDF costs more than the rest of the leg: such
/// a leg uses the lazy exact field instead (world::LazyDistanceField), which computes only the
/// voxels that A* and the optimizer ask about, so a long leg pays for its path, not for its box.
constexpr std::size_t kMaxEsdfVoxels = std::size_t{1} << 20;

/// What every stage of one leg needs to know about the body and the world.
struct LegFrame {
  double r = 0.0;       // bounding radius
  double R = 0.0;       // bounding radius + clearance: the inflated radius
  double ground = 0.0;  // the ground plane's height
  Aabb bounds;
  Vec3 start, end;              // resting centres (end: hover point for a hover goal)
  Vec3 climb_top, descent_top;  // tops of the vertical climb and descent
  double start_corridor_z = 0.0, end_corridor_z = 0.0;
  SurfaceId start_support = kAir, end_support = kAir;
  bool landing = true;
};

LegFrame makeFrame(const world::World& world, const AerialRequest& req, const AerialRobot& robot,
                   const AerialSettings& s) {
  LegFrame f;
  f.r = robot.bounding_radius;
  f.R = robot.bounding_radius + robot.limits.clearance;
  f.ground = world.groundHeight();
  f.bounds = world.bounds();
  f.start = req.start;
  f.end = req.end;
  f.landing = !req.hover_goal;
  const double margin =
      std::max(s.resolution, 0.1);  // the climb top's voxel lies clear of the support
  f.start_corridor_z = req.start_support_z + f.R;
  f.end_corridor_z = req.end_support_z + f.R;
  f.climb_top =
      Vec3(req.start.x(), req.start.y(), std::max(req.start.z(), f.start_corridor_z + margin));
  f.descent_top =
      f.landing ? Vec3(req.end.x(), req.end.y(), std::max(req.end.z(), f.end_corridor_z + margin))
                : req.end;
  f.start_support = world.surfaceAt(Vec3(req.start.x(), req.start.y(), req.start_support_z), 1e-6);
  f.end_support = world.surfaceAt(Vec3(req.end.x(), req.end.y(), req.end_support_z), 1e-6);
  return f;
}

/// Configuration-space margin to the ground (inflated radius) and the bounds (the body stays
/// inside), with the gradient of the nearest one.
double boundaryDistance(const LegFrame& f, const Vec3& q, Vec3* grad) {
  double best = q.z() - f.ground - f.R;
  Vec3 g = Vec3::UnitZ();
  for (int a = 0; a < 3; ++a) {
    const double hi = f.bounds.max[a] - q[a] - f.r;
    if (hi < best) best = hi, g = -Vec3::Unit(a);
    const double lo = q[a] - f.bounds.min[a] - f.r;
    if (a < 2 && lo < best) best = lo, g = Vec3::Unit(a);
  }
  if (grad) *grad = g;
  return best;
}

/// A voxel is free when its centre keeps the inflated radius from every obstacle (the ESDF screens,
/// the exact shapes decide within its discretization band) and from the ground, and the body stays
/// in bounds.
class FreeSpace {
 public:
  FreeSpace(const world::World& world, const world::Esdf* esdf,
            const world::LazyDistanceField* lazy, const VoxelGrid& grid, const LegFrame& f)
      : world_(world),
        esdf_(esdf),
        lazy_(lazy),
        grid_(grid),
        f_(f),
        band_(std::sqrt(3.0) * grid.resolution) {}
  bool operator()(const Voxel& v) const {
    const auto [it, inserted] = cache_.try_emplace(grid_.index(v), false);
    if (inserted) it->second = decide(v);
    return it->second;
  }
  /// Exact test of a point (no voxels).
  bool pointFree(const Vec3& p) const {
    return boundaryDistance(f_, p, nullptr) > 0.0 &&
           world_.signedDistanceUpTo(p, f_.R + 1e-3) > f_.R;
  }

 private:
  bool decide(const Voxel& v) const {
    const Vec3 c = grid_.centerOf(v);
    if (boundaryDistance(f_, c, nullptr) <= 0.0) return false;
    if (lazy_) return lazy_->voxelDistance(v) > f_.R;  // exact at the centre (cap > R)
    if (esdf_) {
      const double d = esdf_->voxelDistance(v);
      if (d > f_.R + band_) return true;
      if (d < f_.R - band_) return false;
    }
    return world_.signedDistanceUpTo(c, f_.R + 1e-3) > f_.R;
  }
  const world::World& world_;
  const world::Esdf* esdf_;
  const world::LazyDistanceField* lazy_;
  const VoxelGrid& grid_;
  const LegFrame& f_;
  mutable std::unordered_map<std::size_t, bool> cache_;  // looked up, never iterated
  double band_;
};

/// The leg's box: its ends, climb and descent tops and guide, grown by `margin`, and tall enough to
/// fly over whatever stands in it; clipped to the bounds.
Aabb legBox(const world::World& world, const LegFrame& f, const std::vector<Vec3>& guide,
            double margin) {
  Aabb box{f.start.cwiseMin(f.end), f.start.cwiseMax(f.end)};
  for (const Vec3& p : {f.climb_top, f.descent_top})
    box.min = box.min.cwiseMin(p), box.max = box.max.cwiseMax(p);
  for (const Vec3& p : guide) box.min = box.min.cwiseMin(p), box.max = box.max.cwiseMax(p);
  box.min = (box.min.array() - margin).matrix().cwiseMax(f.bounds.min);
  box.max = (box.max.array() + margin).matrix().cwiseMin(f.bounds.max);
  const Aabb column{Vec3(box.min.x(), box.min.y(), f.bounds.min.z()),
                    Vec3(box.max.x(), box.max.y(), f.bounds.max.z())};
  for (int k : world.obstaclesInBox(column))
    box.max.z() =
        std::max(box.max.z(), world::boundingBox(world.obstacles()[k]).max.z() + f.R + margin);
  box.max.z() = std::min(box.max.z(), f.bounds.max.z());
  return box;
}

VoxelGrid gridOver(const Aabb& box, double res) {
  const Vec3 n = (box.size() / res).array().ceil().max(1.0);
  return VoxelGrid{box.min, res, n.cast<int>()};
}

/// The result of the exact check of one curve (plan.md's take-off/landing corridor and clearance
/// rules).
struct FlightCheck {
  bool ok = true;
  std::string why;
  double length = 0.0, climb = 0.0;
};

/// plan.md's corridor: within 0.01 m of the resting centre horizontally; below the corridor height
/// the bounding sphere may touch only its support, above it the full clearance holds.
bool corridorPointOk(const world::World& world, const LegFrame& f, const Vec3& p, const Vec3& rest,
                     SurfaceId support, double corridor_z) {
  if ((p - rest).head<2>().norm() > plan_format::kClimbCorridorM) return false;
  if (p.z() >= corridor_z)
    return boundaryDistance(f, p, nullptr) >= -1e-9 &&
           world.signedDistanceUpTo(p, f.R + 1e-3) >= f.R - 1e-9;
  const bool ground_ok = support == kGround || p.z() - f.ground >= f.r;
  return ground_ok && world.signedDistanceUpTo(p, f.r + 1e-3, support) >= f.r;
}

/// Dense samples no more than 0.02 m apart; a sample must keep the clearance plus 0.01 m, so the
/// curve between samples keeps it too.
FlightCheck checkFlight(const world::World& world, const LegFrame& f, const UniformBspline& curve) {
  FlightCheck out;
  double vmax = 1e-9;
  const UniformBspline velocity = curve.derivative();
  for (const Vec3& d : velocity.controlPoints()) vmax = std::max(vmax, d.norm());
  const double T = curve.duration();
  const int steps = std::max(2, static_cast<int>(std::ceil(T * vmax / 0.02)));
  const double tol = 0.5 * vmax * T / steps;
  bool climbing = true;
  int descent_from = steps + 1;  // first sample of the final descent below the corridor height
  if (f.landing)
    while (descent_from > 0 &&
           curve.evaluate(T * (descent_from - 1) / steps).z() < f.end_corridor_z + tol)
      --descent_from;
  Vec3 prev = curve.evaluate(0.0);
  for (int k = 0; k <= steps && out.ok; ++k) {
    const Vec3 p = curve.evaluate(T * k / steps);
    out.length += (p - prev).norm();
    out.climb += std::max(0.0, p.z() - prev.z());
    prev = p;
    climbing = climbing && p.z() < f.start_corridor_z + tol;
    if (climbing) {
      out.ok = corridorPointOk(world, f, p, f.start, f.start_support, f.start_corridor_z);
      if (!out.ok) out.why = "take-off corridor violated";
    } else if (k >= descent_from) {
      out.ok = corridorPointOk(world, f, p, f.end, f.end_support, f.end_corridor_z);
      if (!out.ok) out.why = "landing corridor violated";
    } else {
      out.ok = boundaryDistance(f, p, nullptr) >= tol &&
               world.signedDistanceUpTo(p, f.R + tol + 1e-3) >= f.R + tol;
      if (!out.ok) out.why = "collision";
    }
  }
  return out;
}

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

/// Signed distance to the obstacles with its gradient.
using DistanceField = std::function<double(const Vec3&, Vec3*)>;

/// Everything the back end (Sec. 4.1.3) works on.
struct BackEnd {
  const world::World& world;
  DistanceField field;  ///< the ESDF or the lazy exact field; empty for collision "guided"
  const LegFrame& frame;
  const AerialRobot& robot;
  const AerialSettings& settings;
  const Termination& stop;
  std::vector<Vec3> astar_path;
};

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

/// eq. 11 minimized once with the chosen collision term (rounds of anchors for "guided").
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

struct Trajectory {
  std::vector<Vec3> q;
  double dt = 0.0;
  FlightCheck check;
};

/// The optimized curve, retried with a heavier collision term, and the initial curve as a last
/// resort; the first that passes the exact check wins.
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

std::string astarFailure(const std::string& reason) {
  if (reason == "start not free") return "no free space above the take-off point";
  return reason;
}

/// The reduced path with its ends replaced by the exact climb and descent tops (Sec. 4.1.2).
std::vector<Vec3> keyPoints(const VoxelGrid& grid, const FreeVoxel& free, const AstarResult& a,
                            const LegFrame& f) {
  std::vector<Vec3> keys;
  for (int i : longestVisiblePath(grid, free, a.voxels)) keys.push_back(grid.centerOf(a.voxels[i]));
  keys.front() = f.climb_top;
  if (!a.truncated) keys.back() = f.descent_top;
  if (keys.size() == 1) keys.push_back(keys.front());
  return keys;
}

void fillSegment(AerialResult& out, const Trajectory& t) {
  const UniformBspline curve(t.q, t.dt, 3);
  out.segment.degree = 3;
  out.segment.knot_interval_s = t.dt;
  out.segment.control_points = t.q;
  out.segment.samples = denseSamples(curve, plan_format::kFlightSampleStepS);
  out.length_m = t.check.length;
  out.climb_m = t.check.climb;
}

}  // namespace

AerialResult planFlight(const world::World& world, const AerialRequest& request,
                        const AerialRobot& robot, const AerialSettings& settings,
                        const Termination& stop) {
  if (settings.collision != "esdf" && settings.collision != "guided")
    throw std::invalid_argument("aerial collision must be esdf or guided, got " +
                                settings.collision);
  if (!(robot.bounding_radius > 0.0))
    throw std::invalid_argument("aerial robot: bounding_radius must be the robot's (> 0)");
  AerialResult out;
  LegFrame frame = makeFrame(world, request, robot, settings);
  const Aabb box = legBox(world, frame, request.guide, settings.esdf_margin);

  const Stopwatch esdf_timer;
  std::unique_ptr<world::Esdf> esdf;
  std::unique_ptr<world::LazyDistanceField> lazy;
  VoxelGrid grid = gridOver(box, settings.resolution);
  out.used_esdf = settings.collision == "esdf" && grid.size() <= kMaxEsdfVoxels;
  out.used_lazy_field = settings.collision == "esdf" && !out.used_esdf;
  if (out.used_esdf) {
    esdf = std::make_unique<world::Esdf>(world, box, settings.resolution, stop);
    grid = esdf->grid();
  } else if (out.used_lazy_field) {
    // Exact up to every margin the back end asks for (d_min grows by 2 resolutions in retries).
    const double cap = frame.R + settings.d_min + 4.0 * settings.resolution;
    lazy = std::make_unique<world::LazyDistanceField>(world, grid.origin, grid.resolution,
                                                      grid.dims, cap);
  }
  out.esdf_ms = esdf_timer.ms();
  out.esdf_cpu_ms = esdf_timer.cpuMs();
  if ((esdf && !esdf->complete()) || stop.expired()) {
    out.reason = "time limit";
    return out;
  }
  const FreeSpace space(world, esdf.get(), lazy.get(), grid, frame);
  const FreeVoxel free = [&space](const Voxel& v) { return space(v); };

  const Stopwatch astar_timer;
  const AstarSettings as{settings.epsilon1, settings.epsilon2, settings.astar_max_expansions};
  const AstarResult a = guidedAstar(grid, free, grid.voxelOf(frame.climb_top),
                                    grid.voxelOf(frame.descent_top), request.guide, as, stop);
  out.astar_ms = astar_timer.ms();
  out.astar_cpu_ms = astar_timer.cpuMs();
  out.astar_expansions = a.expansions;
  if (!a.found) {
    out.reason = astarFailure(a.reason);
    return out;
  }
  for (const Voxel& v : a.voxels) out.astar_path.push_back(grid.centerOf(v));

  const Stopwatch prune_timer;
  std::vector<Vec3> keys = keyPoints(grid, free, a, frame);
  out.prune_ms = prune_timer.ms();
  out.prune_cpu_ms = prune_timer.cpuMs();
  if (a.truncated) {  // the end point lies in an obstacle: end hovering at the last safe point
    out.truncated = true;
    frame.landing = false;
    frame.end = frame.descent_top = keys.back();
    out.reason = "end point in an obstacle: truncated to the last safe point";
  }

  const Stopwatch optimize_timer;
  std::vector<std::vector<Vec3>> pieces{{frame.start, frame.climb_top}, keys};
  if (frame.landing) pieces.push_back({frame.descent_top, frame.end});
  const double dt0 = settings.control_point_spacing / robot.limits.max_vel;
  const InitialControlPoints init =
      initialControlPoints(pieces, dt0, robot.limits.max_vel, robot.limits.max_acc);
  // The back end only ever lengthens the knot interval (time reallocation), so the initial curve's
  // duration bounds the flight's from below: a leg that cannot fit skips the optimization.
  if ((static_cast<double>(init.points.size()) - 3.0) * dt0 > robot.limits.max_flight_s) {
    out.optimize_ms = optimize_timer.ms();
    out.optimize_cpu_ms = optimize_timer.cpuMs();
    out.reason = "flight exceeds max_flight_s";
    return out;
  }
  DistanceField field;
  if (esdf) field = [&esdf](const Vec3& p, Vec3* g) { return esdf->distance(p, g); };
  if (lazy) field = [&lazy](const Vec3& p, Vec3* g) { return lazy->distance(p, g); };
  const BackEnd be{world, field, frame, robot, settings, stop, out.astar_path};
  const Trajectory t = backEnd(be, init, 1, dt0);
  out.optimize_ms = optimize_timer.ms();
  out.optimize_cpu_ms = optimize_timer.cpuMs();
  out.key_points = keys;
  out.key_points.insert(out.key_points.begin(), frame.start);
  if (frame.landing) out.key_points.push_back(frame.end);

  if (!t.check.ok) {
    out.reason = stop.expired() ? "time limit" : "no safe trajectory: " + t.check.why;
    return out;
  }
  const double duration = (static_cast<int>(t.q.size()) - 3) * t.dt;
  if (duration > robot.limits.max_flight_s) {
    out.reason = "flight exceeds max_flight_s";
    return out;
  }
  fillSegment(out, t);
  out.ok = true;
  return out;
}

}  // namespace tensegrone::aerial
