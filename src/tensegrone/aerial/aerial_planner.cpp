#include "tensegrone/aerial/aerial_planner.hpp"

#include <stdexcept>

#include "tensegrone/aerial/detail/back_end.hpp"
#include "tensegrone/aerial/detail/front_end.hpp"
#include "tensegrone/aerial/detail/leg_frame.hpp"
#include "tensegrone/aerial/guided_astar.hpp"
#include "tensegrone/aerial/time_allocation.hpp"
#include "tensegrone/core/bspline.hpp"
#include "tensegrone/core/plan_format.hpp"
#include "tensegrone/core/stopwatch.hpp"

namespace tensegrone::aerial {
namespace {

void fillSegment(AerialResult& out, const Trajectory& t) {
  const UniformBspline curve(t.q, t.dt, 3);
  out.segment.degree = 3;
  out.segment.knot_interval_s = t.dt;
  out.segment.control_points = t.q;
  out.segment.samples = denseSamples(curve, plan_format::kFlightSampleStepS);
  out.length_m = t.check.length;
  out.climb_m = t.check.climb;
}

/// `out` without a flight: kTimeout if `stop` fired, else kNoSolution; `reason` says why.
AerialResult& fail(AerialResult& out, const Termination& stop, const std::string& reason) {
  out.status = stop.expired() ? PlannerStatus::kTimeout : PlannerStatus::kNoSolution;
  out.reason = reason;
  return out;
}

}  // namespace

AerialResult planFlight(const world::World& world, const AerialRequest& request,
                        const AerialRobot& robot, const AerialSettings& settings,
                        const Termination& stop) {
  if (!(robot.bounding_radius > 0.0))
    throw std::invalid_argument("aerial robot: bounding_radius must be the robot's (> 0)");
  AerialResult out;
  LegFrame frame = makeFrame(world, request, robot, settings);
  const Aabb box = legBox(world, frame, request.guide, settings.esdf_margin);

  // Front end: the leg's field, guided A* (Sec. 4.1.1) and pruning (Sec. 4.1.2).
  const Stopwatch esdf_timer;
  const LegField field = makeField(world, box, frame, settings);
  out.used_lazy_field = field.lazy != nullptr;
  out.esdf_ms = esdf_timer.ms();
  out.esdf_cpu_ms = esdf_timer.cpuMs();
  if (stop.expired()) {
    out.status = PlannerStatus::kTimeout;
    out.reason = "time limit";
    return out;
  }
  const VoxelGrid& grid = field.grid;
  const FreeSpace space(world, field, frame);
  const FreeVoxel free = [&space](const Voxel& v) { return space(v); };
  // No flight is shorter than the straight line at top speed: a leg that cannot fit its endurance
  // fails before the A* (a free end point: an end in an obstacle truncates the flight).
  if (free(grid.voxelOf(frame.descent_top)) &&
      (frame.end - frame.start).norm() / robot.limits.max_vel > robot.limits.max_flight_s) {
    out.reason = "flight exceeds max_flight_s";
    return out;
  }

  const Stopwatch astar_timer;
  const AstarSettings as{settings.epsilon1, settings.epsilon2, settings.astar_max_expansions};
  const AstarResult a = guidedAstar(grid, free, grid.voxelOf(frame.climb_top),
                                    grid.voxelOf(frame.descent_top), request.guide, as, stop);
  out.astar_ms = astar_timer.ms();
  out.astar_cpu_ms = astar_timer.cpuMs();
  out.astar_expansions = a.expansions;
  if (!a.found) return fail(out, stop, astarFailure(a.reason));
  for (const Voxel& v : a.voxels) out.astar_path.push_back(grid.centerOf(v));

  const Stopwatch prune_timer;
  std::vector<Vec3> keys = keyPoints(grid, free, a, frame);
  out.prune_ms = prune_timer.ms();
  out.prune_cpu_ms = prune_timer.cpuMs();
  if (a.truncated) {  // the end point lies in an obstacle: end hovering at the last safe point
    frame.landing = false;
    frame.end = frame.descent_top = keys.back();
    out.reason = "end point in an obstacle: truncated to the last safe point";
  }

  // Back end (Sec. 4.1.3): the B-spline through the key points, optimized and checked.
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
  const BackEnd be{world, field.distance(), frame, robot, settings, stop, out.astar_path};
  const Trajectory t = backEnd(be, init, 1, dt0);
  out.optimize_ms = optimize_timer.ms();
  out.optimize_cpu_ms = optimize_timer.cpuMs();
  out.key_points = keys;
  out.key_points.insert(out.key_points.begin(), frame.start);
  if (frame.landing) out.key_points.push_back(frame.end);

  if (!t.check.ok)
    return fail(out, stop, stop.expired() ? "time limit" : "no safe trajectory: " + t.check.why);
  const double duration = (static_cast<int>(t.q.size()) - 3) * t.dt;
  if (duration > robot.limits.max_flight_s) {
    out.reason = "flight exceeds max_flight_s";
    return out;
  }
  fillSegment(out, t);
  out.status = a.truncated ? PlannerStatus::kApproximateSolution : PlannerStatus::kExactSolution;
  return out;
}

}  // namespace tensegrone::aerial
