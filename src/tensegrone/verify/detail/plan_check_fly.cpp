// The flight rules of docs/verify.md (fly.*, time and modes of flights).
#include <algorithm>
#include <cmath>

#include "tensegrone/core/plan_format.hpp"
#include "tensegrone/verify/detail/plan_checker.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify::detail {

bool Checker::checkFly(int seg, const FlySegment& f, Pose* pose) {
  if (!sc_.robot.can_fly) add(seg, -1, "modes", "this robot cannot fly");
  const int n = static_cast<int>(f.control_points.size());
  if (f.degree < 1 || n < f.degree + 1 || !(f.knot_interval_s > 0.0)) {
    add(seg, -1, "fly.bspline",
        "needs degree >= 1, more control points than the degree, knot_interval_s > 0");
    return true;
  }
  if (std::abs(f.t0 - totals_.end_time) > 1e-6)
    add(seg, -1, "time", "t0 must be when the previous segment ends");
  if (std::find(takeoff_.begin(), takeoff_.end(), canonicalFace(pose->face)) == takeoff_.end()) {
    add(seg, -1, "fly.takeoff-face", "the robot does not rest on a takeoff face");
  }
  const double T = flightDuration(f);
  const bool last = seg + 1 == static_cast<int>(plan_.segments.size());
  const bool hover = last && sc_.goal.on == kAir;
  checkRestingEnds(seg, f, hover);
  const CurveEval eval{f};
  if ((eval(0, 0) - pose->center).norm() > opt_.tol_m)
    add(seg, -1, "fly.start", "p(0) is not the resting centre");
  checkSamples(seg, f, T, eval);
  const Vec3 end = eval(T, 0);
  SurfaceId landing = kAir;
  double landing_h = 0.0;
  Pose landed = *pose;
  if (!hover) {
    if (last || plan_.segments[seg + 1].mode() != Mode::kRoll ||
        plan_.segments[seg + 1].roll().steps.empty()) {
      add(seg, -1, "fly.landing",
          "a flight that does not end in a hover goal must be followed by the landing pose");
    } else {
      const RollSegment& next = plan_.segments[seg + 1].roll();
      landing = next.on;
      landing_h = surfaceHeight(landing);
      landed = Pose{landing, pose->face, end, next.steps[0].rotation};
      if ((next.steps[0].center - end).norm() > opt_.tol_m) {
        add(seg + 1, 0, "fly.landing", "the landing pose's centre is not p(T)");
      }
    }
  }
  checkFlightPath(seg, f, T, eval, *pose, landing, landing_h, hover);
  ++totals_.flights;
  totals_.landings += hover ? 0 : 1;
  totals_.flight_time += T;
  totals_.end_time = f.t0 + T;
  if (totals_.flight_time > sc_.robot.aerial.max_flight_s + 1e-9) {
    add(seg, -1, "fly.max_flight_s",
        "flights last " + fmt(totals_.flight_time) + " s in all, more than max_flight_s");
  }
  *pose = landed;
  return !hover;
}

void Checker::checkRestingEnds(int seg, const FlySegment& f, bool hover) {
  const auto& q = f.control_points;
  const int n = static_cast<int>(q.size()), p = f.degree;
  for (int i = 1; i < p && i < n; ++i) {
    if ((q[i] - q[0]).norm() > opt_.tol_m)
      add(seg, -1, "fly.rest", "the curve must start at rest (Q0 = ... = Q_p-1)");
    if ((q[n - 1 - i] - q[n - 1]).norm() > opt_.tol_m) {
      add(seg, -1, "fly.rest",
          hover ? "a hover goal ends with v = a = 0" : "the curve must end at rest");
    }
  }
}

void Checker::checkSamples(int seg, const FlySegment& f, double T, const CurveEval& eval) {
  if (f.samples.empty() || std::abs(f.samples.front().t) > 1e-9 ||
      std::abs(f.samples.back().t - T) > 1e-6) {
    add(seg, -1, "fly.samples", "samples must run from t = 0 to the curve's end " + fmt(T) + " s");
  }
  for (std::size_t i = 0; i < f.samples.size(); ++i) {
    const auto& s = f.samples[i];
    const int k = static_cast<int>(i);
    if (i > 0 && s.t - f.samples[i - 1].t > plan_format::kFlightSampleStepS + 1e-9)
      add(seg, k, "fly.samples",
          "samples more than " + fmt(plan_format::kFlightSampleStepS) + " s apart");
    if (i > 0 && s.t <= f.samples[i - 1].t)
      add(seg, k, "fly.samples", "sample times must increase");
    if ((eval(s.t, 0) - s.p).norm() > opt_.tol_m || (eval(s.t, 1) - s.v).norm() > 1e-5 ||
        (eval(s.t, 2) - s.a).norm() > 1e-4) {
      add(seg, k, "fly.samples", "sample disagrees with the curve");
    }
  }
}

/// Take-off and landing corridors, clearance elsewhere, bounds, per-axis limits; arc length and
/// climb.
void Checker::checkFlightPath(int seg, const FlySegment& f, double T, const CurveEval& eval,
                              const Pose& start, SurfaceId landing, double landing_h, bool hover) {
  (void)f;
  const auto& lim = sc_.robot.aerial;
  const double R = plan_.robot.bounding_radius, c = lim.clearance, tol = opt_.clearance_tol_m;
  const double start_h = surfaceHeight(start.surface);
  const double dt = opt_.flight_step_m / std::max(lim.max_vel * plan_format::kLimitSlack, 1e-3);
  const int n = std::max(2, static_cast<int>(std::ceil(T / dt)));
  const Vec3 p_start = eval(0, 0), p_end = eval(T, 0);
  // Corridor phases: before the centre first reaches start_h + R + c, after it last leaves
  // landing_h + R + c.
  std::vector<Vec3> pts(n + 1);
  for (int i = 0; i <= n; ++i) pts[i] = eval(T * i / n, 0);
  int up = n + 1, down = -1;
  for (int i = 0; i <= n && up > n; ++i) {
    if (pts[i].z() >= start_h + R + c) up = i;
  }
  for (int i = n; i >= 0 && !hover && down < 0; --i) {
    if (pts[i].z() >= landing_h + R + c) down = i;
  }
  if (hover) down = n + 1;
  bool reported_clear = false, reported_limit = false, reported_corridor = false;
  for (int i = 0; i <= n; ++i) {
    const Vec3& p = pts[i];
    if (i > 0) {
      totals_.fly_length += (p - pts[i - 1]).norm();
      totals_.climb += std::max(0.0, p.z() - pts[i - 1].z());
    }
    const bool in_takeoff = i<up, in_landing = i> down;
    if (in_takeoff || in_landing) {
      const Vec3& rest = in_takeoff ? p_start : p_end;
      const SurfaceId support = in_takeoff ? start.surface : landing;
      if ((p - rest).head<2>().norm() > plan_format::kClimbCorridorM + opt_.tol_m &&
          !reported_corridor) {
        add(seg, i, "fly.corridor",
            "the centre strays more than " + fmt(plan_format::kClimbCorridorM) +
                " m from the resting centre near the support");
        reported_corridor = true;
      }
      if (world_.signedDistanceUpTo(p, R + 1.0, support) < R - tol && !reported_clear) {
        add(seg, i, "fly.clearance",
            "the bounding sphere touches an obstacle other than its support");
        reported_clear = true;
      }
    } else if (!reported_clear) {
      const double d = world_.signedDistanceUpTo(p, R + c + 1.0);
      const Aabb& b = world_.bounds();
      const bool in_bounds = (p.array() - R >= b.min.array() - tol).all() &&
                             (p.array() + R <= b.max.array() + tol).all();
      if (d < R + c - tol || p.z() - world_.groundHeight() < R + c - tol || !in_bounds) {
        add(seg, i, "fly.clearance",
            "at t = " + fmt(T * i / n) +
                " s the sphere of bounding_radius + clearance meets an obstacle, the ground or "
                "the bounds");
        reported_clear = true;
      }
    }
    const Vec3 v = eval(T * i / n, 1), a = eval(T * i / n, 2);
    if (!reported_limit && (v.cwiseAbs().maxCoeff() > plan_format::kLimitSlack * lim.max_vel ||
                            a.cwiseAbs().maxCoeff() > plan_format::kLimitSlack * lim.max_acc)) {
      add(seg, i, "fly.limits",
          "per-axis |v| or |a| exceeds " + fmt(plan_format::kLimitSlack) +
              " x the limit at t = " + fmt(T * i / n) + " s");
      reported_limit = true;
    }
  }
}

}  // namespace tensegrone::verify::detail
