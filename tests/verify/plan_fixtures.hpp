#pragma once
// Small hand-built plans for the verifier's tests, made from exact rolls and explicit B-splines.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/verify/plan_check.hpp"

namespace tensegrone::testing {

/// A 20 x 20 x 6 m world, ground rollable, one box of 2 x 2 x 2 m at (10, 10) with a rollable top.
///
///   y 20 +--------------------+
///        |                    |
///        |        [B]         |   B: box 0, top at z = 2
///        |                    |
///      0 +S-------------------+ x 20   S: start (2, 2) on face (0, 9, 10)
inline Scenario smallScenario() {
  Scenario sc;
  sc.name = "verify-fixture";
  sc.world.bounds = Aabb{Vec3(0, 0, 0), Vec3(20, 20, 6)};
  Obstacle box;
  box.type = ShapeType::kBox;
  box.center = Vec3(10, 10, 1);
  box.size = Vec3(2, 2, 2);
  box.top_rollable = true;
  sc.world.obstacles.push_back(box);
  sc.start.position = Vec2(2, 2);
  sc.start.face = {0, 9, 10};
  sc.goal.position = Vec3(12, 2, 0);
  sc.goal.tolerance = 30.0;
  return sc;
}

/// True when some violation breaks `rule`.
inline bool hasRule(const std::vector<verify::Violation>& v, const std::string& rule) {
  return std::any_of(v.begin(), v.end(), [&](const auto& x) { return x.rule == rule; });
}

/// The violations one a line, for failure messages.
inline std::string dump(const std::vector<verify::Violation>& v) {
  std::string s;
  for (const auto& x : v) s += x.str() + "\n";
  return s;
}

inline Quat canonical(Quat q) {
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

inline RobotSummary robotOf(const Scenario& sc, const Tensegrity& g) {
  RobotSummary r;
  r.rod_length = sc.robot.tensegrity.rod_length;
  r.open_face_apex_deg = sc.robot.tensegrity.open_face_apex_deg;
  r.nodes_body.assign(g.nodesBody().begin(), g.nodesBody().end());
  r.takeoff_faces = g.takeoffFaces(sc.robot.tensegrity);
  r.bounding_radius = g.boundingRadius();
  return r;
}

/// Rolls `n` times from `pose`, each time onto the neighbour whose roll heads most along +x.
inline RollSegment rollEast(const Tensegrity& g, Pose pose, int n, double t0, double roll_s) {
  RollSegment seg;
  seg.on = pose.surface;
  seg.steps.push_back({t0, "start", pose.face, pose.center, canonical(pose.rotation)});
  for (int k = 0; k < n; ++k) {
    const int from = g.faceIndex(pose.face);
    Pose best;
    double best_x = -1e9;
    for (const auto& nb : g.neighbours(from)) {
      const Pose p = g.roll(pose, nb.face);
      if (p.center.x() > best_x) {
        best_x = p.center.x();
        best = p;
      }
    }
    pose = best;
    seg.steps.push_back({t0 + k * roll_s, "u", pose.face, pose.center, canonical(pose.rotation)});
  }
  return seg;
}

/// A flight straight up, across and down: resting ends, vertical climb and descent.
inline FlySegment hop(const Vec3& from, const Vec3& to, double top_z, double dt) {
  FlySegment f;
  f.knot_interval_s = dt;
  const Vec3 up(from.x(), from.y(), top_z), down(to.x(), to.y(), top_z);
  f.control_points = {from, from, from, (from + up) / 2, up, down, (to + down) / 2, to, to, to};
  const double T = verify::flightDuration(f);
  for (int i = 0; i <= static_cast<int>(std::ceil(T / 0.05)); ++i) {
    const double t = std::min(T, i * 0.05);
    f.samples.push_back({t, verify::evalUniformBspline(f.control_points, 3, dt, t, 0),
                         verify::evalUniformBspline(f.control_points, 3, dt, t, 1),
                         verify::evalUniformBspline(f.control_points, 3, dt, t, 2)});
    if (t == T) break;
  }
  return f;
}

/// Costs computed here by the formula of scenario.md, the flight's length by fine integration of
/// |v|.
inline void fillCosts(const Scenario& sc, Plan& plan) {
  PlanCost c;
  double climb = 0.0, end = 0.0;
  int landings = 0;
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const auto& s = plan.segments[i];
    if (s.mode() == Mode::kRoll) {
      for (std::size_t k = 1; k < s.roll().steps.size(); ++k) {
        c.roll_length_m +=
            (s.roll().steps[k].center - s.roll().steps[k - 1].center).head<2>().norm();
        ++c.rolls;
      }
      end =
          s.roll().steps.back().t + (s.roll().steps.size() > 1 ? sc.robot.tensegrity.roll_s : 0.0);
    } else {
      const double T = verify::flightDuration(s.fly());
      const int n = 200000;
      Vec3 prev = s.fly().control_points.front();
      for (int j = 1; j <= n; ++j) {
        const Vec3 p = verify::evalUniformBspline(s.fly().control_points, 3,
                                                  s.fly().knot_interval_s, T * j / n);
        c.fly_length_m += (p - prev).norm();
        climb += std::max(0.0, p.z() - prev.z());
        prev = p;
      }
      ++c.flights;
      landings += i + 1 < plan.segments.size();
      end = s.fly().t0 + T;
    }
  }
  const auto& e = sc.robot.energy;
  c.energy = e.roll_per_m * c.roll_length_m + e.fly_per_m * c.fly_length_m + e.climb_per_m * climb +
             e.takeoff * c.flights + e.landing * landings;
  c.duration_s = end;
  plan.cost = c;
}

}  // namespace tensegrone::testing
