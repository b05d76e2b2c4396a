#pragma once
// A simulation trace as plain data (tensegrone-trace/1, docs/trace.md): what a robot would measure
// while it executes a plan (node positions, never the simulator's internals).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone {

enum class Verdict { kReached, kOffTolerance, kWrongFace, kUnexpectedContact, kUnstable, kTimeout };

/// A pose as measured: centre = mean of the 12 nodes, the face = the three nodes on the support,
/// yaw as docs/scenario.md defines it.
struct MeasuredPose {
  double t = 0.0;  ///< simulated seconds from the run's start
  Vec3 center = Vec3::Zero();
  double yaw_deg = 0.0;
  FaceNodes face{0, 0, 0};
  bool face_known = false;  ///< false while no three nodes rest on a support
};

struct RollRecord {
  int segment = 0;
  int step = 0;  ///< index in the plan's RollSegment::steps (>= 1)
  Vec3 planned_center = Vec3::Zero();
  double planned_yaw_deg = 0.0;
  FaceNodes planned_face{0, 0, 0};
  MeasuredPose measured;
};

struct FlightRecord {
  int segment = 0;
  double max_tracking_error_m = 0.0;
  double rms_tracking_error_m = 0.0;
  FaceNodes landing_face{0, 0, 0};
  MeasuredPose landed;
};

struct ContactRecord {
  double t = 0.0;
  int obstacle = -1;  ///< index in world.obstacles
  std::string part;   ///< "rod N" or "hull"
  Vec3 where = Vec3::Zero();
};

struct LegVerdict {
  int segment = 0;
  Verdict verdict = Verdict::kReached;
  double end_error_m = 0.0;
  std::string reason;
};

/// A closed-loop replan (docs/execute.md): when, why, how long the robot waited for it, what
/// changed.
struct ReplanRecord {
  double t = 0.0;            ///< simulated seconds when the robot stopped to plan
  int segment = 0;           ///< the executed plan's segment being repaired
  std::string why;           ///< e.g. "face (0, 4, 8) down, planned (0, 4, 10)"
  std::string scope;         ///< "leg", "mission" or "none" (nothing reaches the goal)
  double wait_s = 0.0;       ///< the robot's wait at rest: a fixed slot per scope (simulated time)
  double planning_ms = 0.0;  ///< measured CPU time (written under the trace's timing)
  std::string change;        ///< e.g. "3 planned rolls -> 4 rolls"
  bool ok = false;
};

struct RunTrace {
  int run = 1;
  std::uint64_t seed = 1;
  std::map<std::string, double> parameters;  ///< the perturbed values this run used (name -> value)
  std::vector<RollRecord> rolls;
  std::vector<FlightRecord> flights;
  std::vector<ContactRecord> unexpected_contacts;
  std::vector<LegVerdict> legs;
  std::vector<MeasuredPose> path;     ///< sampled measured poses for the viewer (capped)
  std::vector<ReplanRecord> replans;  ///< closed loop only (written only when closed_loop)
  bool closed_loop = false;
  Verdict verdict = Verdict::kReached;
  std::string reason;
  double end_error_m = 0.0;
  double rolled_m = 0.0;  ///< planned rolling distance executed
  double sim_s = 0.0;
  long steps = 0;
};

struct Quantiles {
  double median = 0.0;
  double p95 = 0.0;
};

struct TraceSummary {
  int runs = 0;
  double success_rate = 0.0;
  Quantiles end_error_m, roll_center_error_m, roll_yaw_error_deg, error_per_10m_rolled_m;
  double sim_s = 0.0;
};

struct TraceTiming {  ///< outside the byte-identity rule
  double wall_s = 0.0;
  double real_time_factor = 0.0;
  double steps_per_s = 0.0;
};

struct Trace {
  std::string scenario;
  std::string scenario_sha256;
  std::string plan_sha256;
  std::string gait_sha256;
  std::uint64_t seed = 1;
  std::string perturb;  ///< the SPEC as given, "" for nominal
  std::vector<RunTrace> runs;
  TraceSummary summary;
  TraceTiming timing;
};

const char* toString(Verdict v);

}  // namespace tensegrone
