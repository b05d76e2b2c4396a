#pragma once
// A plan as plain data (shared/spec/plan.md, tensegrone-plan/1).
#include <string>
#include <vector>

#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"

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

struct Segment {
  Mode mode = Mode::kRoll;
  RollSegment roll;  ///< when mode == kRoll
  FlySegment fly;    ///< when mode == kFly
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
  std::string status = "solved";
  std::uint64_t seed = 1;
  std::string stopped_by = "budget";
  RobotSummary robot;
  PlanCost cost;
  PlanTiming timing;
  std::vector<Segment> segments;
  GuidePath guide;                    ///< the guide path this plan followed (extra field)
  std::vector<std::string> attempts;  ///< why earlier guide paths failed (extra field)
};

}  // namespace tensegrone
