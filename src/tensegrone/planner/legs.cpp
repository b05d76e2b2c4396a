#include "tensegrone/planner/legs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "tensegrone/aerial/aerial_planner.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/rolling/rolling_planner.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::planner {
namespace {

/// Consecutive roll legs on one surface are one leg.
std::vector<GuideLeg> mergedLegs(const GuidePath& guide) {
  std::vector<GuideLeg> legs;
  for (const auto& leg : guide.legs) {
    if (!legs.empty() && leg.mode == Mode::kRoll && legs.back().mode == Mode::kRoll &&
        legs.back().surface == leg.surface) {
      auto& poly = legs.back().polyline;
      poly.insert(poly.end(), leg.polyline.begin() + (leg.polyline.empty() ? 0 : 1),
                  leg.polyline.end());
      legs.back().cost += leg.cost;
    } else {
      legs.push_back(leg);
    }
  }
  return legs;
}

/// The state of the robot while a guide path is followed.
class LegRunner {
 public:
  LegRunner(const LegContext& ctx, const Pose& start, Rng& rng)
      : ctx_(ctx),
        rng_(rng),
        pose_(start),
        takeoff_(ctx.geometry.takeoffFaces(ctx.scenario.robot.tensegrity)) {}

  Attempt run(const GuidePath& guide) {
    const std::vector<GuideLeg> legs = mergedLegs(guide);
    const auto& goal = ctx_.scenario.goal;
    for (std::size_t i = 0; i < legs.size() && a_.reason.empty(); ++i) {
      const GuideLeg& leg = legs[i];
      const bool last = i + 1 == legs.size();
      if (leg.mode == Mode::kRoll) {
        if (last) {
          roll(leg.surface, goal.position.head<2>(), goal.tolerance, goalFaces(), leg.polyline,
               "final roll leg");
        } else {
          roll(leg.surface, leg.polyline.back().head<2>(), kSwitchTolerance, takeoff_, leg.polyline,
               "roll leg before take-off");
        }
      } else {
        fly(leg, last ? nullptr : &legs[i + 1]);
      }
    }
    if (a_.reason.empty()) finishAtGoal();
    a_.ok = a_.reason.empty();
    a_.time_s = t_;
    a_.flight_s = flight_s_;
    return std::move(a_);
  }

 private:
  static constexpr double kSwitchTolerance =
      0.6;  ///< a take-off may start this far from the switch point
  /// A long roll leg's pieces: at most this long (m), each ending within kPieceTolerance of its
  /// cut point on any face (about two rolls' travel, so that a cut costs little), their regions
  /// at most kPieceMarginM beyond their stretch of the guide (the guide is a roll path already:
  /// the region leaves room round it, not for another route). Measured on scale-1000
  /// (docs/benchmarks.md, Roadmap query region): shorter pieces pay each request's own
  /// post-pass more often, longer ones larger fields.
  static constexpr double kPieceM = 60.0;
  static constexpr double kPieceTolerance = 0.5;
  static constexpr double kPieceMarginM = 10.0;

  std::vector<FaceNodes> goalFaces() const {
    const auto& g = ctx_.scenario.goal;
    if (g.face_requirement == FaceRequirement::kTakeoff) return takeoff_;
    if (g.face_requirement == FaceRequirement::kFace) return {canonicalFace(g.face)};
    return {};
  }

  bool onTakeoffFace() const {
    return std::find(takeoff_.begin(), takeoff_.end(), canonicalFace(pose_.face)) != takeoff_.end();
  }

  void fail(const std::string& why) {
    if (a_.reason.empty()) a_.reason = why;
  }

  /// A roll leg; with the region on, a long one is rolled piece by piece (rollPieces), each
  /// piece's fields and sampling in the box of its own stretch of the guide: the leg's cost then
  /// grows with its length, where one box round a long diagonal leg is as large as the world.
  /// A piece without a plan (not a timeout) hands the rest of the leg to one request in the
  /// rest's box, as without pieces.
  void roll(SurfaceId surface, const Vec2& target, double tolerance,
            const std::vector<FaceNodes>& faces, const std::vector<Vec3>& guide,
            const std::string& what) {
    if (!ctx_.scenario.robot.can_roll) {
      fail(what + ": this robot cannot roll");
      return;
    }
    const std::vector<std::vector<Vec3>> pieces =
        ctx_.leg_margin > 0.0 ? rollPieces(guide, kPieceM) : std::vector<std::vector<Vec3>>{guide};
    const double piece_margin = pieces.size() > 1 ? std::min(ctx_.leg_margin, kPieceMarginM) : 0.0;
    std::size_t k = 0;
    for (; k + 1 < pieces.size(); ++k) {
      const Vec2 cut = pieces[k].back().head<2>();
      const PlannerStatus status =
          request(surface, cut, kPieceTolerance, {}, pieces[k], what, piece_margin);
      if (status == PlannerStatus::kExactSolution) {
        if (!a_.reason.empty()) return;  // over max_roll_s
        continue;
      }
      if (status == PlannerStatus::kTimeout) {
        fail(what + " on " + surfaceName(surface) + ": time limit");
        return;
      }
      break;
    }
    std::vector<Vec3> rest = pieces[k];
    for (std::size_t j = k + 1; j < pieces.size(); ++j)
      rest.insert(rest.end(), pieces[j].begin() + 1, pieces[j].end());
    const bool last_piece = pieces.size() > 1 && k + 1 == pieces.size();
    const PlannerStatus status =
        request(surface, target, tolerance, faces, rest, what, last_piece ? piece_margin : 0.0);
    if (status != PlannerStatus::kExactSolution && a_.reason.empty()) {
      const std::string why = status == PlannerStatus::kTimeout ? "time limit" : last_reason_;
      fail(what + " on " + surfaceName(surface) + ": " + why);
    }
  }

  /// One rolling request from the current pose, its region `margin` (> 0; else the leg's)
  /// beyond its start, target and guide; on success its steps are appended (and max_roll_s
  /// checked), else last_reason_ says why.
  PlannerStatus request(SurfaceId surface, const Vec2& target, double tolerance,
                        const std::vector<FaceNodes>& faces, const std::vector<Vec3>& guide,
                        const std::string& what, double margin) {
    const Stopwatch watch;
    rolling::RollRequest req;
    req.surface = surface;
    req.start = pose_;
    req.goal = target;
    req.tolerance = tolerance;
    req.final_faces = faces;
    req.guide = guide;
    req.region = legRegion(target, guide, margin > 0.0 ? margin : ctx_.leg_margin);
    const rolling::RollResult res = ctx_.rolling.plan(req, rng_, ctx_.termination);
    a_.rolling_ms += watch.ms();
    if (!res.ok()) {
      last_reason_ = res.reason;
      return res.status == PlannerStatus::kTimeout ? PlannerStatus::kTimeout
                                                   : PlannerStatus::kNoSolution;
    }
    appendRollSteps(surface, res.steps);
    const double max_roll = ctx_.scenario.robot.energy.max_roll_s;
    if (max_roll > 0.0 && a_.roll_s > max_roll + 1e-9) {
      a_.over_endurance = true;
      fail(what + " on " + surfaceName(surface) + ": rolls last " + seconds(a_.roll_s) +
           " s in all, more than max_roll_s (" + seconds(max_roll) + " s)");
    }
    return PlannerStatus::kExactSolution;
  }

  /// With the roadmap's query region on (legRegionMargin > 0), a roll leg's fields and sampling
  /// stay in the box of its start, target and guide grown by that margin: its cost follows the
  /// leg, not the world (docs/roadmap.md, Query region). Off: the whole surface.
  std::optional<Aabb> legRegion(const Vec2& target, const std::vector<Vec3>& guide,
                                double margin) const {
    if (!(margin > 0.0)) return std::nullopt;
    Aabb box{pose_.center, pose_.center};
    const auto grow = [&box](const Vec3& p) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    };
    grow(Vec3(target.x(), target.y(), pose_.center.z()));
    for (const Vec3& p : guide) grow(p);
    box.min.head<2>() -= Vec2::Constant(margin);
    box.max.head<2>() += Vec2::Constant(margin);
    return box;
  }

  static std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", s);
    return buf;
  }

  void appendRollSteps(SurfaceId surface, const std::vector<rolling::RolledStep>& steps) {
    const PrimitiveLibrary& library = ctx_.rolling.library();
    RollSegment* seg = openRollSegment(surface, "start");
    for (std::size_t k = 1; k < steps.size(); ++k) {
      const Pose& p = steps[k].pose;
      RollStep st{t_, steps[k].primitive, canonicalFace(p.face), p.center, canonical(p.rotation)};
      a_.roll_length_m += (p.center - pose_.center).head<2>().norm();
      seg->steps.push_back(st);
      // A roll lasts what the library says (calibrated libraries measure it; geometric: roll_s).
      const double d =
          library.outcome(ctx_.geometry.faceIndex(pose_.face), ctx_.geometry.faceIndex(p.face))
              .duration_s;
      t_ += d;
      a_.roll_s += d;
      pose_ = p;
      ++a_.rolls;
    }
  }

  /// The trailing roll segment on `surface`, or a new one whose step 0 is the current pose.
  RollSegment* openRollSegment(SurfaceId surface, const std::string& first) {
    if (a_.segments.empty() || a_.segments.back().mode() != Mode::kRoll ||
        a_.segments.back().roll().on != surface) {
      Segment s;
      s.motion = RollSegment{};
      s.roll().on = surface;
      s.roll().steps.push_back(
          RollStep{t_, first, canonicalFace(pose_.face), pose_.center, canonical(pose_.rotation)});
      a_.segments.push_back(std::move(s));
    }
    return &a_.segments.back().roll();
  }

  static Quat canonical(Quat q) {
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    return q;
  }

  void fly(const GuideLeg& leg, const GuideLeg* next) {
    const auto& sc = ctx_.scenario;
    if (!sc.robot.can_fly) {
      fail("fly leg: this robot cannot fly");
      return;
    }
    if (!onTakeoffFace()) {
      roll(pose_.surface, pose_.center.head<2>(), 1.0, takeoff_, {}, "roll to a takeoff face");
      if (!a_.reason.empty()) return;
    }
    const double R = ctx_.geometry.boundingRadius();
    if (ctx_.world.signedDistance(pose_.center, pose_.surface) < R) {
      fail("take-off spot on " + surfaceName(pose_.surface) +
           " is too close to an obstacle to climb");
      return;
    }
    aerial::AerialRequest req;
    req.start = pose_.center;
    req.start_support_z = ctx_.world.surfaceHeight(pose_.surface);
    req.guide = leg.polyline;
    Pose landing = pose_;
    const bool hover = next == nullptr && sc.goal.on == kAir;
    if (hover) {
      req.hover_goal = true;
      req.end = sc.goal.position;
    } else {
      const SurfaceId s = next ? next->surface : sc.goal.on;
      const Vec2 xy = next ? leg.polyline.back().head<2>() : sc.goal.position.head<2>();
      const double radius = next ? kSwitchTolerance : sc.goal.tolerance;
      if (!landingPose(s, xy, radius, &landing)) {
        fail("no clear landing spot on " + surfaceName(s) + " near the switch point");
        return;
      }
      req.end = landing.center;
      req.end_support_z = ctx_.world.surfaceHeight(s);
    }
    aerial::AerialRobot robot{sc.robot.aerial, R};
    robot.limits.max_flight_s =
        sc.robot.aerial.max_flight_s - flight_s_;  // what is left of the plan's
    const Stopwatch watch;
    aerial::AerialResult res =
        aerial::planFlight(ctx_.world, req, robot, sc.planner.aerial, ctx_.termination);
    a_.aerial_ms += watch.ms();
    if (res.status != PlannerStatus::kExactSolution) {
      a_.over_endurance = a_.over_endurance || res.reason == "flight exceeds max_flight_s";
      fail("flight from " + surfaceName(pose_.surface) + ": " + res.reason);
      return;
    }
    flight_s_ +=
        res.segment.control_points.size() > 3
            ? (res.segment.control_points.size() - res.segment.degree) * res.segment.knot_interval_s
            : 0.0;
    if (flight_s_ > sc.robot.aerial.max_flight_s) {
      a_.over_endurance = true;
      fail("flights exceed max_flight_s");
      return;
    }
    Segment s;
    s.motion = FlySegment{};
    s.fly() = std::move(res.segment);
    s.fly().t0 = t_;
    t_ += (s.fly().control_points.size() - s.fly().degree) * s.fly().knot_interval_s;
    a_.segments.push_back(std::move(s));
    a_.fly_length_m += res.length_m;
    a_.climb_m += res.climb_m;
    ++a_.flights;
    if (hover) {
      hovering_ = true;
      return;
    }
    ++a_.landings;
    pose_ = landing;
    openRollSegment(landing.surface, "landing");
  }

  /// Whether the flight's descent top above a landing centre keeps the aerial clearance from
  /// everything but the support, with a voxel to spare: the aerial leg's A* needs that voxel free
  /// (docs/aerial.md, leg frame), or it ends the flight hovering short of the landing.
  bool descentClear(SurfaceId s, double h, const Vec3& centre) const {
    const auto& sc = ctx_.scenario;
    const double Ra = ctx_.geometry.boundingRadius() + sc.robot.aerial.clearance;
    const double res = sc.planner.aerial.resolution;
    const Vec3 top(centre.x(), centre.y(), h + Ra + std::max(res, 0.1));
    return ctx_.world.signedDistanceUpTo(top, Ra + res + 1e-3, s) >= Ra + res;
  }

  /// A resting pose with the current attitude (a flight keeps it up to yaw) on surface s, within
  /// `radius` of xy, whose bounding sphere keeps the rolling clearance from everything but its
  /// support.
  bool landingPose(SurfaceId s, const Vec2& xy, double radius, Pose* out) const {
    const double h = ctx_.world.surfaceHeight(s);
    const double R = ctx_.geometry.boundingRadius() + ctx_.scenario.robot.tensegrity.clearance;
    const double yaw = ctx_.geometry.yawOf(pose_);
    for (int ring = 0; ring <= 6; ++ring) {
      const double r = radius * ring / 6.0;
      const int n = ring == 0 ? 1 : 6 * ring;
      for (int k = 0; k < n; ++k) {
        const double phi = 2.0 * kPi * k / n;
        const Vec2 p = xy + r * Vec2(std::cos(phi), std::sin(phi));
        Pose cand = ctx_.geometry.restingPose(s, h, canonicalFace(pose_.face), p, yaw);
        if (ctx_.world.signedDistance(cand.center, s) < R || !descentClear(s, h, cand.center))
          continue;
        const auto nodes = ctx_.geometry.worldNodes(cand);
        bool supported = true;
        for (int i : cand.face)
          supported = supported && ctx_.world.onSurface(s, nodes[i].head<2>());
        // The contact nodes lie on the support up to rounding (a yawed pose puts them at ~1e-17
        // below a ground at height 0): the bounds hold them within 1e-9 m.
        const Aabb& b = ctx_.world.bounds();
        const Aabb grown{(b.min.array() - 1e-9).matrix(), (b.max.array() + 1e-9).matrix()};
        for (const auto& q : nodes) supported = supported && grown.contains(q);
        if (supported) {
          *out = cand;
          return true;
        }
      }
    }
    return false;
  }

  void finishAtGoal() {
    const auto& g = ctx_.scenario.goal;
    if (g.on == kAir) {
      if (!hovering_) fail("the guide path does not end in the air");
      return;
    }
    if (hovering_ || pose_.surface != g.on) {
      fail("the guide path does not end on the goal's surface");
      return;
    }
    const auto faces = goalFaces();
    const bool face_ok = faces.empty() || std::find(faces.begin(), faces.end(),
                                                    canonicalFace(pose_.face)) != faces.end();
    const bool near = (pose_.center.head<2>() - g.position.head<2>()).norm() <= g.tolerance;
    if (!face_ok || !near) {
      roll(g.on, g.position.head<2>(), g.tolerance, faces, {}, "final roll to the goal");
    }
  }

  std::string surfaceName(SurfaceId s) const {
    return s == kGround ? std::string("the ground") : "surface " + std::to_string(s);
  }

  const LegContext& ctx_;
  Rng& rng_;
  Pose pose_;
  std::vector<FaceNodes> takeoff_;
  Attempt a_;
  double t_ = 0.0;
  double flight_s_ = 0.0;
  bool hovering_ = false;
  std::string last_reason_;
};

}  // namespace

double footprintRadius(const Tensegrity& geometry) {
  double r = 0.0;
  for (int f = 0; f < Tensegrity::kFaces; ++f) {
    const double h = geometry.centreHeight(f);
    r = std::max(
        r, std::sqrt(std::max(0.0, geometry.boundingRadius() * geometry.boundingRadius() - h * h)));
  }
  return r;
}

roadmap::BodyFigures bodyFigures(const Tensegrity& geometry, const Scenario& scenario,
                                 const FaceNodes& start_face) {
  roadmap::BodyFigures body;
  body.body_radius = geometry.boundingRadius();
  body.footprint_radius = footprintRadius(geometry);
  body.start_centre_height = geometry.centreHeight(geometry.faceIndex(start_face));
  const auto& g = scenario.goal;
  body.goal_centre_height = g.face_requirement == FaceRequirement::kFace
                                ? geometry.centreHeight(geometry.faceIndex(g.face))
                                : body.start_centre_height;
  return body;
}

double estimatedRollingTime(const PrimitiveLibrary& library, const Scenario& scenario,
                            const GuidePath& guide) {
  double metres = 0.0;
  for (const GuideLeg& leg : guide.legs) {
    if (leg.mode != Mode::kRoll) continue;
    for (std::size_t i = 1; i < leg.polyline.size(); ++i)
      metres += (leg.polyline[i] - leg.polyline[i - 1]).head<2>().norm();
  }
  return metres / library.maxRollTravel() * scenario.robot.tensegrity.roll_s;
}

std::vector<std::vector<Vec3>> rollPieces(const std::vector<Vec3>& guide, double piece_m) {
  double length = 0.0;
  for (std::size_t i = 1; i < guide.size(); ++i)
    length += (guide[i] - guide[i - 1]).head<2>().norm();
  if (!(piece_m > 0.0) || length <= 1.5 * piece_m) return {guide};
  const int n = static_cast<int>(std::ceil(length / piece_m));
  const double each = length / n;
  std::vector<std::vector<Vec3>> pieces(1, {guide.front()});
  double along = 0.0;  // arc length at guide[i - 1]
  for (std::size_t i = 1; i < guide.size(); ++i) {
    const Vec3& a = guide[i - 1];
    const Vec3& b = guide[i];
    const double d = (b - a).head<2>().norm();
    // Cuts inside this segment, the last piece's end excepted.
    while (static_cast<int>(pieces.size()) < n && along + d >= each * pieces.size()) {
      const double t = d > 0.0 ? (each * pieces.size() - along) / d : 1.0;
      const Vec3 cut = a + std::clamp(t, 0.0, 1.0) * (b - a);
      pieces.back().push_back(cut);
      pieces.push_back({cut});
    }
    if (pieces.back().back() != b) pieces.back().push_back(b);
    along += d;
  }
  return pieces;
}

double legRegionMargin(const Scenario& scenario, const Roadmap& roadmap) {
  const double margin = scenario.planner.roadmap.region_margin_m;
  if (margin > 0.0) return margin;
  if (margin < 0.0 || roadmap.region.whole_world) return 0.0;
  return roadmap.region.half_width;
}

Pose startPose(const LegContext& ctx) {
  const auto& s = ctx.scenario.start;
  return ctx.geometry.restingPose(s.on, ctx.world.surfaceHeight(s.on), canonicalFace(s.face),
                                  s.position, deg2rad(s.yaw_deg));
}

Attempt followGuidePath(const LegContext& ctx, const GuidePath& guide, const Pose& start,
                        Rng& rng) {
  return LegRunner(ctx, start, rng).run(guide);
}

Plan assemblePlan(const LegContext& ctx, Attempt a, const GuidePath& guide) {
  const auto& sc = ctx.scenario;
  Plan plan;
  plan.scenario = sc.name;
  plan.scenario_sha256 = sc.sha256;
  if (sc.world.map) plan.map_sha256 = sc.world.map->sha256;
  plan.seed = sc.planner.seed;
  auto& r = plan.robot;
  r.rod_length = sc.robot.tensegrity.rod_length;
  r.open_face_apex_deg = sc.robot.tensegrity.open_face_apex_deg;
  r.nodes_body.assign(ctx.geometry.nodesBody().begin(), ctx.geometry.nodesBody().end());
  r.takeoff_faces = ctx.geometry.takeoffFaces(sc.robot.tensegrity);
  r.bounding_radius = ctx.geometry.boundingRadius();
  r.primitives = sc.robot.tensegrity.primitives;
  r.primitives_sha256 = sc.robot.tensegrity.primitives_sha256;
  const auto& e = sc.robot.energy;
  plan.cost.roll_length_m = a.roll_length_m;
  plan.cost.fly_length_m = a.fly_length_m;
  plan.cost.rolls = a.rolls;
  plan.cost.flights = a.flights;
  plan.cost.duration_s = a.time_s;
  plan.cost.energy = e.roll_per_m * a.roll_length_m + e.fly_per_m * a.fly_length_m +
                     e.climb_per_m * a.climb_m + e.takeoff * a.flights + e.landing * a.landings;
  plan.segments = std::move(a.segments);
  plan.guide = guide;
  return plan;
}

namespace {

struct Components {
  std::size_t start = 0, goal = 0;  ///< nodes in the start's and in the goal's component
  bool joined = false;              ///< one component holds both
};

/// The components holding roadmap nodes 0 (the start) and 1 (the goal), edges taken both ways.
Components startAndGoalComponents(const Roadmap& roadmap) {
  std::vector<int> parent(roadmap.nodes.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  const auto find = [&parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const RoadmapEdge& e : roadmap.edges) parent[find(e.a)] = find(e.b);
  Components c;
  if (parent.size() < 2) return c;
  const int rs = find(0), rg = find(1);
  for (std::size_t i = 0; i < parent.size(); ++i) {
    const int r = find(static_cast<int>(i));
    c.start += r == rs;
    c.goal += r == rg;
  }
  c.joined = rs == rg;
  return c;
}

std::string placeName(SurfaceId on) {
  return on == kAir      ? "in the air"
         : on == kGround ? "on the ground"
                         : "on surface " + std::to_string(on);
}

}  // namespace

/// The enclosed side is the one whose roadmap component is the smaller: sampling spreads over the
/// open side, while an enclosure holds the few nodes that fit inside it.
std::string noGuidePathReason(const LegContext& ctx, const Roadmap& roadmap) {
  const auto& sc = ctx.scenario;
  std::string modes = sc.robot.can_roll && sc.robot.can_fly
                          ? "joint"
                          : (sc.robot.can_roll ? "terrestrial" : "aerial");
  if (!sc.robot.can_fly && sc.goal.on != sc.start.on) {
    return "the goal lies " + placeName(sc.goal.on) +
           ", another surface than the start's, and this robot cannot fly";
  }
  const Components c = startAndGoalComponents(roadmap);
  const std::size_t start_nodes = c.start, goal_nodes = c.goal;
  std::string what;
  if (c.joined) {
    what = "no guide path between start and goal";
  } else if (start_nodes < goal_nodes) {
    what = "start enclosed " + placeName(sc.start.on);
  } else if (goal_nodes < start_nodes) {
    what = "goal enclosed " + placeName(sc.goal.on);
  } else {
    what = "start (" + placeName(sc.start.on) + ") and goal (" + placeName(sc.goal.on) +
           ") both enclosed";
  }
  return what + ": the " + modes + " roadmap (" + std::to_string(roadmap.nodes.size()) +
         " nodes from " + std::to_string(roadmap.samples) + " samples; " +
         std::to_string(start_nodes) + " reach the start, " + std::to_string(goal_nodes) +
         " the goal) connects no path from the start";
}

}  // namespace tensegrone::planner
