// The goal and cost rules of docs/verify.md.
#include <algorithm>
#include <cmath>

#include "tensegrone/verify/detail/plan_checker.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify::detail {

void Checker::checkGoal(const Pose& pose, bool at_rest) {
  const auto& g = sc_.goal;
  if (g.on == kAir) {
    const bool ends_in_flight =
        !plan_.segments.empty() && plan_.segments.back().mode() == Mode::kFly;
    if (!ends_in_flight || at_rest) {
      add(-1, -1, "goal", "a hover goal must end the plan in flight");
      return;
    }
    const FlySegment& f = plan_.segments.back().fly();
    const Vec3 end =
        evalUniformBspline(f.control_points, f.degree, f.knot_interval_s, flightDuration(f));
    if ((end - g.position).norm() > g.tolerance + opt_.tol_m)
      add(-1, -1, "goal", "the hover point is not within tolerance of the goal");
    return;
  }
  if (!at_rest || !sameSurface(pose.surface, g.on)) {
    add(-1, -1, "goal", "the plan does not end resting on the goal's surface");
    return;
  }
  if ((pose.center.head<2>() - g.position.head<2>()).norm() > g.tolerance + opt_.tol_m) {
    add(-1, -1, "goal", "the final centre is not within tolerance of the goal");
  }
  const FaceNodes f = canonicalFace(pose.face);
  if (g.face_requirement == FaceRequirement::kTakeoff &&
      std::find(takeoff_.begin(), takeoff_.end(), f) == takeoff_.end()) {
    add(-1, -1, "goal", "the final face is not a takeoff face");
  }
  if (g.face_requirement == FaceRequirement::kFace && f != canonicalFace(g.face)) {
    add(-1, -1, "goal", "the final face is not the goal's face");
  }
}

void Checker::checkCosts() {
  const auto& c = plan_.cost;
  const auto& e = sc_.robot.energy;
  const double energy = e.roll_per_m * totals_.roll_length + e.fly_per_m * totals_.fly_length +
                        e.climb_per_m * totals_.climb + e.takeoff * totals_.flights +
                        e.landing * totals_.landings;
  const auto near = [&](double a, double b) {
    return std::abs(a - b) <= opt_.cost_rel_tol * std::max(1.0, std::abs(b));
  };
  if (c.rolls != totals_.rolls)
    add(-1, -1, "cost",
        "rolls is " + std::to_string(c.rolls) + ", counted " + std::to_string(totals_.rolls));
  if (c.flights != totals_.flights) add(-1, -1, "cost", "flights does not match the segments");
  if (!near(c.roll_length_m, totals_.roll_length))
    add(-1, -1, "cost", "roll_length_m should be " + fmt(totals_.roll_length));
  if (!near(c.fly_length_m, totals_.fly_length))
    add(-1, -1, "cost", "fly_length_m should be " + fmt(totals_.fly_length));
  if (!near(c.energy, energy)) add(-1, -1, "cost", "energy should be " + fmt(energy));
  if (!near(c.duration_s, totals_.end_time))
    add(-1, -1, "cost", "duration_s should be " + fmt(totals_.end_time));
}

}  // namespace tensegrone::verify::detail
