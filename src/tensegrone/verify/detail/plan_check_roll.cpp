// The rolling rules of docs/verify.md (roll.*, continuity, time of rolls).
#include <algorithm>
#include <cmath>

#include "tensegrone/verify/detail/plan_checker.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify::detail {

Pose Checker::checkRoll(int seg, const RollSegment& r, Pose prev) {
  if (!sc_.robot.can_roll && r.steps.size() > 1) add(seg, -1, "modes", "this robot cannot roll");
  if (r.on != kGround && world_.surface(r.on) == nullptr) {
    add(seg, -1, "roll.surface", "on names no rollable surface");
    return prev;
  }
  if (r.steps.empty()) return prev;
  double h = surfaceHeight(r.on);
  if (truthMode()) {
    // A plan made in a map rests on the map's estimate of the surface: its own plane, within the
    // support tolerance of the truth's height. The rules below hold on that plane.
    const double plane = contactHeight(r.steps[0]);
    if (std::abs(plane - h) > opt_.support_tol_m) {
      add(seg, 0, "roll.contact",
          "the support plane " + fmt(plane) + " m is more than " + fmt(opt_.support_tol_m) +
              " m from the truth surface's height " + fmt(h) + " m");
    }
    h = plane;
  }
  checkSameRest(seg, r.steps[0], prev, r.on);
  if (std::abs(r.steps[0].t - totals_.end_time) > 1e-6) {
    add(seg, 0, "time",
        "step 0 must start when the previous segment ends (" + fmt(totals_.end_time) + " s)");
  }
  Pose cur{r.on, r.steps[0].face, r.steps[0].center, r.steps[0].rotation};
  for (int k = 0; k < static_cast<int>(r.steps.size()); ++k) {
    const RollStep& st = r.steps[k];
    Pose next{r.on, st.face, st.center, st.rotation};
    if (!checkResting(seg, k, next, h)) return next;
    if (k > 0) {
      checkRollStep(seg, k, cur, next, h);
      if (st.t <
          r.steps[k - 1].t + (k > 1 ? rollDuration(r.steps[k - 2], r.steps[k - 1]) : 0.0) - 1e-9) {
        add(seg, k, "time", "a roll starts before the previous one ended");
      }
      totals_.roll_length += (next.center - cur.center).head<2>().norm();
      ++totals_.rolls;
    }
    cur = next;
  }
  const std::size_t n = r.steps.size();
  totals_.end_time =
      r.steps.back().t + (n > 1 ? rollDuration(r.steps[n - 2], r.steps[n - 1]) : 0.0);
  return cur;
}

/// How long the roll a -> b takes: the library's outcome (geometric: the robot's roll_s).
double Checker::rollDuration(const RollStep& a, const RollStep& b) const {
  const int from = geometry_->faceIndex(a.face), to = geometry_->faceIndex(b.face);
  if (from < 0 || to < 0 || !adjacent(a.face, b.face, nullptr)) return sc_.robot.tensegrity.roll_s;
  return library_->outcome(from, to).duration_s;
}

/// Step 0 of a roll segment is the pose the robot is in: the start, or where a flight landed.
void Checker::checkSameRest(int seg, const RollStep& st, const Pose& prev, SurfaceId on) {
  if (canonicalFace(st.face) != canonicalFace(prev.face))
    add(seg, 0, "continuity", "step 0's face is not the current face");
  // Truth mode: the start is the truth's, on the truth's height; the plan's on the map's.
  const Vec3 d = st.center - prev.center;
  if (truthMode() ? d.head<2>().norm() > opt_.tol_m || std::abs(d.z()) > opt_.support_tol_m
                  : d.norm() > opt_.tol_m) {
    add(seg, 0, "continuity", "step 0's centre is not where the robot is");
  }
  if (!sameSurface(on, prev.surface))
    add(seg, 0, "continuity", "on is not the surface the robot rests on");
  // Equal up to a yaw: the start fixes the yaw too; after a flight any yaw is allowed.
  Quat rel = st.rotation * prev.rotation.inverse();
  const bool yaw_only = std::abs(rel.x()) < 1e-6 && std::abs(rel.y()) < 1e-6;
  const bool first = seg == 0 || (seg > 0 && plan_.segments[seg - 1].mode() == Mode::kRoll);
  if (!yaw_only || (first && std::abs(rel.z()) > 1e-6)) {
    add(seg, 0, "continuity", "step 0's rotation is not the current attitude");
  }
}

bool Checker::checkResting(int seg, int k, const Pose& p, double h) {
  const double qn = p.rotation.norm();
  if (std::abs(qn - 1.0) > 1e-9 || p.rotation.w() < -1e-12) {
    add(seg, k, "roll.rotation", "rotation must be a unit quaternion with w >= 0");
    return false;
  }
  const FaceNodes f = p.face;
  if (f != canonicalFace(f) ||
      std::find(hull_.faces.begin(), hull_.faces.end(), f) == hull_.faces.end()) {
    add(seg, k, "roll.face", "face must be a hull face in ascending order");
    return false;
  }
  const Nodes w = worldNodes(p.rotation, p.center);
  for (int i = 0; i < 12; ++i) {
    const bool contact = std::find(f.begin(), f.end(), i) != f.end();
    if (contact && std::abs(w[i].z() - h) > opt_.tol_m) {
      add(seg, k, "roll.contact",
          "node " + std::to_string(i) + " of the face is not on the surface");
      return false;
    }
    if (!contact && w[i].z() < h - opt_.tol_m) {
      add(seg, k, "roll.contact", "node " + std::to_string(i) + " is below the surface");
      return false;
    }
  }
  for (int i : f) {
    if (!world_.onSurface(p.surface, w[i].head<2>())) {
      add(seg, k, "roll.support", "contact node " + std::to_string(i) + " is off its surface");
    }
  }
  std::string why;
  if (!bodyClear(w, p.surface, &why)) add(seg, k, "roll.clearance", why);
  return true;
}

void Checker::checkRollStep(int seg, int k, const Pose& a, const Pose& b, double h) {
  std::array<int, 2> edge{};
  if (!adjacent(a.face, b.face, &edge)) {
    add(seg, k, "roll.adjacent", "face is not adjacent to the previous face");
    return;
  }
  const Nodes wa = worldNodes(a.rotation, a.center), wb = worldNodes(b.rotation, b.center);
  if (library_->calibrated()) {
    if (!matchesLibrary(seg, k, a, b, h)) return;
  } else {
    for (int e : edge) {
      if ((wa[e] - wb[e]).norm() > opt_.tol_m) {
        add(seg, k, "roll.edge-fixed", "node " + std::to_string(e) + " of the shared edge moved");
        return;
      }
    }
  }
  // A calibrated step is swept as the exact roll about the shared edge it stands for (its end
  // pose is checked at rest like every step).
  const Pose swept = library_->calibrated() ? geometry_->roll(a, geometry_->faceIndex(b.face)) : b;
  checkSweep(seg, k, a, swept, h, edge);
}

/// Calibrated libraries (plan.md): the step's nodes lie within 1 mm of the library's outcome
/// composed in the previous pose's face frame (docs/primitives.md).
bool Checker::matchesLibrary(int seg, int k, const Pose& a, const Pose& b, double h) {
  const int from = geometry_->faceIndex(a.face), to = geometry_->faceIndex(b.face);
  const RollOutcome& o = library_->outcome(from, to);
  const double yaw = geometry_->yawOf(a);
  const Vec2 xy = a.center.head<2>() + Eigen::Rotation2Dd(yaw) * o.displacement;
  const Pose want = geometry_->restingPose(a.surface, h, b.face, xy, yaw + o.heading_change);
  const Nodes ww = worldNodes(want.rotation, want.center), wb = worldNodes(b.rotation, b.center);
  for (int i = 0; i < 12; ++i) {
    if ((ww[i] - wb[i]).norm() > kCalibratedTolM) {
      add(seg, k, "roll.library",
          "node " + std::to_string(i) + " is " + fmt((ww[i] - wb[i]).norm()) +
              " m from the primitive library's outcome");
      return false;
    }
  }
  return true;
}

void Checker::checkSweep(int seg, int k, const Pose& a, const Pose& b, double h,
                         const std::array<int, 2>& edge) {
  const Nodes wa = worldNodes(a.rotation, a.center);
  // Two fixed points of a rigid motion: a rotation about the shared edge. Sweep it.
  const Quat rel = b.rotation * a.rotation.inverse();
  const double angle = 2.0 * std::acos(std::min(1.0, std::abs(rel.w())));
  double reach = 0.0;
  for (const auto& p : wa) reach = std::max(reach, (p - wa[edge[0]]).norm());
  const int n = std::max(1, static_cast<int>(std::ceil(angle * reach / opt_.sweep_step_m)));
  for (int i = 1; i < n; ++i) {
    const Quat qi = Quat::Identity().slerp(double(i) / n, rel);
    Nodes w;
    for (int j = 0; j < 12; ++j) w[j] = qi * (wa[j] - wa[edge[0]]) + wa[edge[0]];
    std::string why;
    for (const auto& p : w) {
      if (p.z() < h - opt_.tol_m) why = "the body dips below the surface mid-roll";
    }
    if (why.empty() && !bodyClear(w, a.surface, &why)) why = "mid-roll: " + why;
    if (!why.empty()) {
      add(seg, k, "roll.sweep", why);
      return;
    }
  }
}

}  // namespace tensegrone::verify::detail
