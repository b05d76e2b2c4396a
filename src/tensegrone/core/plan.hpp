#pragma once
// A plan as plain data (docs/plan.md, tensegrone-plan/1).
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/status.hpp"

namespace tensegrone {

struct RollStep {
  double t = 0.0;
  std::string primitive = "start";
  FaceNodes face{0, 4, 8};
  Vec3 center = Vec3::Zero();
  Quat rotation = Quat::Identity();
};

struct RollSegment {
  SurfaceId on = kGround;
  std::vector<RollStep> steps;  ///< step 0 is the pose the segment starts from
};

struct FlySample {
  double t = 0.0;  ///< seconds from takeoff
  Vec3 p = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Vec3 a = Vec3::Zero();
};

/// Uniform B-spline p(t) = sum Q_i N_{i,p}(t), knots t_j = (j - p) dt, t in [0, (n - p) dt].
struct FlySegment {
  double t0 = 0.0;
  int degree = 3;
  double knot_interval_s = 0.25;
  std::vector<Vec3> control_points;
  std::vector<FlySample> samples;
};

/// One part of a plan: a roll or a flight, never both.
struct Segment {
  std::variant<RollSegment, FlySegment> motion;

  Segment() = default;                                    ///< an empty roll on the ground
  Segment(RollSegment roll) : motion(std::move(roll)) {}  // NOLINT: a roll is a segment
  Segment(FlySegment fly) : motion(std::move(fly)) {}     // NOLINT: a flight is a segment

  Mode mode() const {
    return std::holds_alternative<FlySegment>(motion) ? Mode::kFly : Mode::kRoll;
  }
  /// The roll or the flight; @throws std::bad_variant_access for the other mode.
  const RollSegment& roll() const { return std::get<RollSegment>(motion); }
  RollSegment& roll() { return std::get<RollSegment>(motion); }
  const FlySegment& fly() const { return std::get<FlySegment>(motion); }
  FlySegment& fly() { return std::get<FlySegment>(motion); }
};

struct PlanCost {
  double energy = 0.0;
  double roll_length_m = 0.0;
  double fly_length_m = 0.0;
  int rolls = 0;
  int flights = 0;
  double duration_s = 0.0;
};

struct PlanTiming {
  double world = 0.0;
  double roadmap = 0.0;
  double rolling = 0.0;
  double aerial = 0.0;
  double total = 0.0;
};

struct RobotSummary {
  double rod_length = 0.8;
  double open_face_apex_deg = 45.0;
  std::vector<Vec3> nodes_body;
  std::vector<FaceNodes> takeoff_faces;
  double bounding_radius = 0.0;
  std::string primitives = "geometric";
  std::string primitives_sha256;
};

struct Plan {
  std::string scenario;
  std::string scenario_sha256;
  std::string map_sha256;  ///< of the scenario's world.map file, empty without one
  PlannerStatus status = PlannerStatus::kExactSolution;  ///< a plan file holds solved plans only
  std::uint64_t seed = 1;
  StopReason stopped_by = StopReason::kBudget;  ///< kBudget, or kDeadline if a clock cut a stage
  RobotSummary robot;
  PlanCost cost;
  PlanTiming timing;
  std::vector<Segment> segments;
  GuidePath guide;                    ///< the guide path this plan followed (extra field)
  std::vector<std::string> attempts;  ///< why earlier guide paths failed (extra field)
  /// The motion a body really made, as measured (docs/execute.md): verify holds it to the rules
  /// that measured motion can meet (docs/verify.md). Written only when true.
  bool executed = false;
};

}  // namespace tensegrone
