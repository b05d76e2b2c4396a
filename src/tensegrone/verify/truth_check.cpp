// A plan made in a map checked against the analytic world the map was scanned from
// (docs/verify.md, "Checking a map's plan against the truth").
#include <algorithm>
#include <cmath>

#include "tensegrone/verify/detail/plan_checker.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify {

// Half a cell (an octree's surface height is a cell's centre) plus the 5 mm within which a cloud's
// median heights fall at 2 cm range noise (docs/maps.md, Surfaces).
double truthSupportTolerance(double map_resolution_m) { return 0.5 * map_resolution_m + 0.005; }

std::vector<Violation> verifyPlanInTruth(const Scenario& truth, const world::World& world,
                                         const Plan& plan, const VerifyOptions& options) {
  std::vector<Violation> out;
  Plan matched = plan;
  for (int i = 0; i < static_cast<int>(matched.segments.size()); ++i) {
    Segment& s = matched.segments[i];
    if (s.mode() != Mode::kRoll || s.roll().steps.empty()) continue;
    RollSegment& r = s.roll();
    // The surface under the body: a map top's label names nothing in the truth, so the support is
    // found where the contact face rests (its centroid), within the support tolerance.
    const RollStep& st = r.steps[0];
    Vec3 c = Vec3::Zero();
    bool faces_ok = true;
    for (int k : st.face) {
      if (k < 0 || k >= static_cast<int>(plan.robot.nodes_body.size())) {
        faces_ok = false;
        break;
      }
      c += (st.rotation * plan.robot.nodes_body[k] + st.center) / 3.0;
    }
    if (!faces_ok) continue;  // the face rule reports it
    const SurfaceId under = world.surfaceAt(c, options.support_tol_m);
    if (under == kAir) {
      out.push_back(Violation{i, 0, "roll.surface",
                              "no rollable surface of the truth within " +
                                  detail::fmt(options.support_tol_m) + " m under the body at (" +
                                  detail::fmt(c.x()) + ", " + detail::fmt(c.y()) + ", " +
                                  detail::fmt(c.z()) + ")"});
      continue;
    }
    r.on = under;
  }
  // The digests are not compared (the checker's truth mode): they name the map's scenario and file.
  for (auto& v : verifyPlan(truth, world, matched, options)) out.push_back(std::move(v));
  return out;
}

}  // namespace tensegrone::verify
