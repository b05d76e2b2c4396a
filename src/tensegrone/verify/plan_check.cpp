// The plan checker: every rule of docs/verify.md, from the plan file, the scenario and the exact
// world geometry alone (no planning code).
#include "tensegrone/verify/plan_check.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "tensegrone/core/plan_format.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify {

constexpr double kCalibratedTolM =
    1e-3;  // plan.md: calibrated steps agree with the library within 1 mm

std::string Violation::str() const {
  std::ostringstream s;
  if (segment >= 0) s << "segment " << segment;
  if (step >= 0) s << " step " << step;
  if (segment >= 0) s << ": ";
  s << rule << ": " << message;
  return s.str();
}

namespace {

using Nodes = std::array<Vec3, 12>;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// The hull of the body derived here from the nodes by brute force: a triple is a face when every
/// other node lies on one side of its plane.
struct Hull {
  std::vector<FaceNodes> faces;
  bool valid = false;
};

Hull hullOf(const std::vector<Vec3>& nodes) {
  Hull h;
  const int n = static_cast<int>(nodes.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) {
        const Vec3 normal = (nodes[b] - nodes[a]).cross(nodes[c] - nodes[a]);
        if (normal.norm() < 1e-12) continue;
        int above = 0, below = 0;
        for (int k = 0; k < n; ++k) {
          const double d = normal.normalized().dot(nodes[k] - nodes[a]);
          above += d > 1e-9;
          below += d < -1e-9;
        }
        if (above == 0 || below == 0) h.faces.push_back({a, b, c});
      }
    }
  }
  h.valid = h.faces.size() == 20;
  return h;
}

bool adjacent(const FaceNodes& f, const FaceNodes& g, std::array<int, 2>* edge) {
  int k = 0;
  for (int a : f) {
    if (std::find(g.begin(), g.end(), a) != g.end()) {
      if (k < 2 && edge != nullptr) (*edge)[k] = a;
      ++k;
    }
  }
  return k == 2;
}

struct Totals {
  double roll_length = 0.0, fly_length = 0.0, climb = 0.0, flight_time = 0.0, end_time = 0.0;
  int rolls = 0, flights = 0, landings = 0;
};

class Checker {
 public:
  Checker(const Scenario& sc, const world::World& w, const Plan& plan, const VerifyOptions& opt)
      : sc_(sc), world_(w), plan_(plan), opt_(opt) {}

  std::vector<Violation> run() {
    if (!checkHeader()) return out_;
    Pose pose = startPose();
    bool at_rest = true;  // false after a flight that ended in a hover
    for (int i = 0; i < static_cast<int>(plan_.segments.size()); ++i) {
      const Segment& s = plan_.segments[i];
      if (!at_rest) {
        add(i, -1, "order", "nothing may follow a hover");
        break;
      }
      if (s.mode() == Mode::kRoll) {
        pose = checkRoll(i, s.roll(), pose);
      } else {
        at_rest = checkFly(i, s.fly(), &pose);
      }
    }
    checkGoal(pose, at_rest);
    checkCosts();
    return out_;
  }

 private:
  void add(int seg, int step, const std::string& rule, const std::string& msg) {
    out_.push_back(Violation{seg, step, rule, msg});
  }

  // ---- header and robot ----
  bool checkHeader() {
    if (!sc_.sha256.empty() && plan_.scenario_sha256 != sc_.sha256) {
      add(-1, -1, "scenario", "scenario_sha256 does not match the scenario file");
    }
    if (plan_.status != PlannerStatus::kExactSolution)
      add(-1, -1, "status", "status must be \"solved\"");
    if (plan_.stopped_by != StopReason::kBudget && plan_.stopped_by != StopReason::kDeadline) {
      add(-1, -1, "stopped_by", "must be \"budget\" or \"deadline\"");
    }
    const auto& r = plan_.robot;
    const auto& t = sc_.robot.tensegrity;
    if (std::abs(r.rod_length - t.rod_length) > 1e-12 ||
        std::abs(r.open_face_apex_deg - t.open_face_apex_deg) > 1e-12) {
      add(-1, -1, "robot", "rod_length / open_face_apex_deg differ from the scenario's robot");
    }
    if (r.nodes_body.size() != 12) {
      add(-1, -1, "robot", "nodes_body must hold 12 nodes");
      return false;
    }
    const Tensegrity geometry(t.rod_length, t.open_face_apex_deg);
    for (int i = 0; i < 12; ++i) {
      if ((r.nodes_body[i] - geometry.nodesBody()[i]).norm() > 1e-9) {
        add(-1, -1, "robot",
            "nodes_body[" + std::to_string(i) + "] is not the scenario robot's node");
      }
    }
    hull_ = hullOf(r.nodes_body);
    if (!hull_.valid) {
      add(-1, -1, "robot", "nodes_body do not form a 20-face hull");
      return false;
    }
    for (const auto& n : r.nodes_body) node_radius_ = std::max(node_radius_, n.norm());
    if (std::abs(r.bounding_radius - node_radius_) > 1e-9) {
      add(-1, -1, "robot", "bounding_radius must be the node sphere's radius " + fmt(node_radius_));
    }
    std::vector<FaceNodes> want = geometry.takeoffFaces(t), got;
    for (const auto& f : r.takeoff_faces) got.push_back(canonicalFace(f));
    std::sort(want.begin(), want.end());
    std::sort(got.begin(), got.end());
    if (want != got) add(-1, -1, "robot", "takeoff_faces differ from the scenario robot's");
    takeoff_ = want;
    if (r.primitives != t.primitives) {
      add(-1, -1, "robot", "primitives differs from the scenario robot's");
    }
    if (!t.primitives_sha256.empty() && r.primitives_sha256 != t.primitives_sha256) {
      add(-1, -1, "robot", "primitives_sha256 does not match the primitive library file");
    }
    geometry_ = std::make_unique<Tensegrity>(t.rod_length, t.open_face_apex_deg);
    // A calibrated library's outcomes are data (measured rolls), not planning code: steps are
    // compared with them (plan.md: within 1 mm). Unreadable files throw InputError (exit 2).
    library_ =
        std::make_unique<PrimitiveLibrary>(PrimitiveLibrary::fromSpec(*geometry_, t, sc_.base_dir));
    return out_.empty();
  }

  Pose startPose() const {
    const Tensegrity geometry(sc_.robot.tensegrity.rod_length,
                              sc_.robot.tensegrity.open_face_apex_deg);
    const auto& s = sc_.start;
    return geometry.restingPose(s.on, surfaceHeight(s.on), canonicalFace(s.face), s.position,
                                deg2rad(s.yaw_deg));
  }

  double surfaceHeight(SurfaceId id) const { return world_.surfaceHeight(id); }

  Nodes worldNodes(const Quat& q, const Vec3& c) const {
    Nodes w;
    for (int i = 0; i < 12; ++i) w[i] = q * plan_.robot.nodes_body[i] + c;
    return w;
  }

  // ---- rolling ----
  Pose checkRoll(int seg, const RollSegment& r, Pose prev) {
    if (!sc_.robot.can_roll && r.steps.size() > 1) add(seg, -1, "modes", "this robot cannot roll");
    if (r.on != kGround && world_.surface(r.on) == nullptr) {
      add(seg, -1, "roll.surface", "on names no rollable surface");
      return prev;
    }
    if (r.steps.empty()) return prev;
    const double h = surfaceHeight(r.on);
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
        if (st.t < r.steps[k - 1].t + (k > 1 ? rollDuration(r.steps[k - 2], r.steps[k - 1]) : 0.0) -
                       1e-9) {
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
  double rollDuration(const RollStep& a, const RollStep& b) const {
    const int from = geometry_->faceIndex(a.face), to = geometry_->faceIndex(b.face);
    if (from < 0 || to < 0 || !adjacent(a.face, b.face, nullptr))
      return sc_.robot.tensegrity.roll_s;
    return library_->outcome(from, to).duration_s;
  }

  /// Step 0 of a roll segment is the pose the robot is in: the start, or where a flight landed.
  void checkSameRest(int seg, const RollStep& st, const Pose& prev, SurfaceId on) {
    if (canonicalFace(st.face) != canonicalFace(prev.face))
      add(seg, 0, "continuity", "step 0's face is not the current face");
    if ((st.center - prev.center).norm() > opt_.tol_m) {
      add(seg, 0, "continuity", "step 0's centre is not where the robot is");
    }
    if (on != prev.surface) add(seg, 0, "continuity", "on is not the surface the robot rests on");
    // Equal up to a yaw: the start fixes the yaw too; after a flight any yaw is allowed.
    Quat rel = st.rotation * prev.rotation.inverse();
    const bool yaw_only = std::abs(rel.x()) < 1e-6 && std::abs(rel.y()) < 1e-6;
    const bool first = seg == 0 || (seg > 0 && plan_.segments[seg - 1].mode() == Mode::kRoll);
    if (!yaw_only || (first && std::abs(rel.z()) > 1e-6)) {
      add(seg, 0, "continuity", "step 0's rotation is not the current attitude");
    }
  }

  bool checkResting(int seg, int k, const Pose& p, double h) {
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

  void checkRollStep(int seg, int k, const Pose& a, const Pose& b, double h) {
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
    const Pose swept =
        library_->calibrated() ? geometry_->roll(a, geometry_->faceIndex(b.face)) : b;
    checkSweep(seg, k, a, swept, h, edge);
  }

  /// Calibrated libraries (plan.md): the step's nodes lie within 1 mm of the library's outcome
  /// composed in the previous pose's face frame (docs/primitives.md).
  bool matchesLibrary(int seg, int k, const Pose& a, const Pose& b, double h) {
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

  void checkSweep(int seg, int k, const Pose& a, const Pose& b, double h,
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

  /// The hull of the nodes keeps the rolling clearance from every obstacle but its support and
  /// stays in the bounds. Faces are checked by Lipschitz subdivision: the distance field changes by
  /// at most the distance moved, so a triangle whose centroid is farther than clearance + its
  /// radius is clear.
  bool bodyClear(const Nodes& w, SurfaceId support, std::string* why) const {
    const Aabb& bounds = world_.bounds();
    for (const auto& p : w) {
      if ((p.array() < bounds.min.array() - opt_.tol_m).any() ||
          (p.array() > bounds.max.array() + opt_.tol_m).any()) {
        *why = "the body leaves the bounds";
        return false;
      }
    }
    const double c = sc_.robot.tensegrity.clearance;
    if (ballClear(w, support, c)) return true;
    for (const auto& f : hull_.faces) {
      if (!triangleClear(w[f[0]], w[f[1]], w[f[2]], support, c, 0)) {
        *why = "the body comes closer than the clearance " + fmt(c) + " m to an obstacle";
        return false;
      }
    }
    // An obstacle wholly inside the hull touches no face: test each nearby obstacle's point nearest
    // the body's centre.
    const Vec3 centre = meanOf(w);
    Aabb box{w[0], w[0]};
    for (const auto& p : w) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
    for (int k : world_.obstaclesInBox(box)) {
      if (world_.surfaceOfObstacle(k) == support && support != kAir) continue;
      const auto d = world::signedDistance(world_.obstacles()[k], centre);
      if (d.distance < 0.0 || insideHull(w, d.closest)) {
        *why = "obstacle " + std::to_string(k) + " is inside the body";
        return false;
      }
    }
    return true;
  }

  /// Exact shortcut: the hull lies in the ball about the nodes' mean reaching the farthest node,
  /// so a ball clear by the clearance makes every face and every obstacle-inside test pass.
  bool ballClear(const Nodes& w, SurfaceId support, double clearance) const {
    const Vec3 centre = meanOf(w);
    double radius = 0.0;
    for (const auto& p : w) radius = std::max(radius, (p - centre).norm());
    return world_.signedDistanceUpTo(centre, clearance + radius + 1.0, support) >=
           clearance + radius;
  }

  static Vec3 meanOf(const Nodes& w) {
    Vec3 centre = Vec3::Zero();
    for (const auto& q : w) centre += q / 12.0;
    return centre;
  }

  bool insideHull(const Nodes& w, const Vec3& p) const {
    const Vec3 centre = meanOf(w);
    for (const auto& f : hull_.faces) {
      Vec3 n = (w[f[1]] - w[f[0]]).cross(w[f[2]] - w[f[0]]);
      if (n.dot(centre - w[f[0]]) > 0) n = -n;
      if (n.dot(p - w[f[0]]) > 0) return false;
    }
    return true;
  }

  bool triangleClear(const Vec3& a, const Vec3& b, const Vec3& c, SurfaceId support,
                     double clearance, int depth) const {
    const Vec3 g = (a + b + c) / 3.0;
    const double r = std::max({(a - g).norm(), (b - g).norm(), (c - g).norm()});
    const double d = world_.signedDistanceUpTo(g, clearance + r + 1.0, support);
    if (d >= clearance + r) return true;
    if (r <= opt_.clearance_tol_m || depth > 14) return d >= clearance - opt_.clearance_tol_m;
    const Vec3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
    return triangleClear(a, ab, ca, support, clearance, depth + 1) &&
           triangleClear(ab, b, bc, support, clearance, depth + 1) &&
           triangleClear(ca, bc, c, support, clearance, depth + 1) &&
           triangleClear(ab, bc, ca, support, clearance, depth + 1);
  }

  // ---- flying ----
  bool checkFly(int seg, const FlySegment& f, Pose* pose) {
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
    const auto eval = [&](double t, int o) {
      return evalUniformBspline(f.control_points, f.degree, f.knot_interval_s, t, o);
    };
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

  void checkRestingEnds(int seg, const FlySegment& f, bool hover) {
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

  template <class Eval>
  void checkSamples(int seg, const FlySegment& f, double T, const Eval& eval) {
    if (f.samples.empty() || std::abs(f.samples.front().t) > 1e-9 ||
        std::abs(f.samples.back().t - T) > 1e-6) {
      add(seg, -1, "fly.samples",
          "samples must run from t = 0 to the curve's end " + fmt(T) + " s");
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
  template <class Eval>
  void checkFlightPath(int seg, const FlySegment& f, double T, const Eval& eval, const Pose& start,
                       SurfaceId landing, double landing_h, bool hover) {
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

  // ---- goal and costs ----
  void checkGoal(const Pose& pose, bool at_rest) {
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
    if (!at_rest || pose.surface != g.on) {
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

  void checkCosts() {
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

  const Scenario& sc_;
  const world::World& world_;
  const Plan& plan_;
  VerifyOptions opt_;
  std::vector<Violation> out_;
  Hull hull_;
  double node_radius_ = 0.0;
  std::vector<FaceNodes> takeoff_;
  Totals totals_;
  std::unique_ptr<Tensegrity> geometry_;
  std::unique_ptr<PrimitiveLibrary> library_;
};

}  // namespace

std::vector<Violation> verifyPlan(const Scenario& scenario, const world::World& world,
                                  const Plan& plan, const VerifyOptions& options) {
  return Checker(scenario, world, plan, options).run();
}

}  // namespace tensegrone::verify
