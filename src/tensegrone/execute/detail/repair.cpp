#include "tensegrone/execute/detail/repair.hpp"

#include <algorithm>
#include <sstream>

#include "tensegrone/core/termination.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/rolling/rolling_planner.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::execute::detail {

FaceNodes sortedFace(FaceNodes f) {
  std::sort(f.begin(), f.end());
  return f;
}

std::string faceText(const FaceNodes& f) {
  std::ostringstream s;
  s << '(' << f[0] << ", " << f[1] << ", " << f[2] << ')';
  return s.str();
}

Pose poseOf(const RollStep& s, SurfaceId on) {
  Pose p;
  p.surface = on;
  p.face = s.face;
  p.center = s.center;
  p.rotation = s.rotation;
  return p;
}

Repairer::Repairer(const Scenario& sc, const GaitTable& gait, std::uint64_t seed,
                   bool avoid_unverified)
    : sc_(sc),
      body_(sc.robot.tensegrity),
      spec_(sc.world),
      library_(PrimitiveLibrary::fromSpec(body_, sc.robot.tensegrity)),
      rng_(sc.planner.seed ^ (seed * 0x9E3779B97F4A7C15ULL), 7) {
  for (const GaitRoll& g : gait.rolls) {
    commands_.insert({g.from, g.to});
    if (avoid_unverified && !g.verified) lost_.insert({g.from, g.to});
  }
  takeoff_ = body_.takeoffFaces(sc.robot.tensegrity);
  rebuild();
}

Repairer::~Repairer() = default;

void Repairer::rebuild() {
  known_ = std::make_unique<world::World>(spec_);
  std::vector<std::pair<int, int>> lost;
  for (const RollKey& k : lost_)
    lost.emplace_back(body_.faceIndex(k.first), body_.faceIndex(k.second));
  rolling_ = std::make_unique<rolling::RollingPlanner>(
      *known_, body_, sc_.robot.tensegrity, sc_.planner.rolling, library_.withoutRolls(lost));
  stale_ = false;
}

void Repairer::addObstacle(const Obstacle& o) {
  spec_.obstacles.push_back(o);
  stale_ = true;
}

bool Repairer::usesLostRoll(const std::vector<RollStep>& steps) const {
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const RollKey key{steps[k - 1].face, steps[k].face};
    if (lost_.count(key) || !commands_.count(key)) return true;
  }
  return false;
}

Repair Repairer::leg(const LegRequest& q, double t) {
  if (stale_) rebuild();
  rolling::RollRequest req;
  req.surface = q.on;
  req.start = q.start;
  req.goal = q.goal;
  req.tolerance = q.tolerance;
  if (q.takeoff) req.final_faces = takeoff_;
  Repair r;
  // A few random streams, for a path that uses no lost roll (docs/execute.md).
  for (int attempt = 0; attempt < 4 && !r.ok; ++attempt) {
    const rolling::RollResult res = rolling_->plan(req, rng_, Termination());
    if (!res.ok()) {
      r.change = "rolling planner: " + res.reason;
      continue;
    }
    std::vector<RollStep> steps;
    for (const rolling::RolledStep& s : res.steps)
      steps.push_back(
          RollStep{t, s.primitive, sortedFace(s.pose.face), s.pose.center, s.pose.rotation});
    if (usesLostRoll(steps)) {
      r.change = "every repair found uses a lost roll";
      continue;
    }
    r.ok = true;
    r.change = std::to_string(steps.size() - 1) + " rolls";
    r.steps = std::move(steps);
  }
  return r;
}

Repair Repairer::mission(const Pose& start, double flight_s_left) {
  if (stale_) rebuild();
  Scenario s = sc_;
  s.world = spec_;
  s.start.on = start.surface;
  s.start.face = sortedFace(start.face);
  s.start.position = start.center.head<2>();
  s.start.yaw_deg = body_.yawOf(start) * 180.0 / M_PI;
  s.robot.aerial.max_flight_s = std::max(0.0, flight_s_left);
  if (flight_s_left <= 0.0) s.robot.can_fly = false;
  Repair r;
  const planner::JointPlanner jp(s);
  const planner::PlanOutcome o =
      jp.plan(Termination::afterSeconds(std::max(1.0, sc_.planner.time_limit_s)));
  if (!o.solved()) {
    r.change = "no plan: " + o.reason;
    return r;
  }
  for (const Segment& g : o.plan.segments)
    if (g.mode() == Mode::kRoll && usesLostRoll(g.roll().steps)) {
      r.change = "the plan found uses a lost roll";
      return r;
    }
  r.ok = true;
  r.change = "new mission plan: " + std::to_string(o.plan.segments.size()) + " segments";
  r.segments = o.plan.segments;
  return r;
}

}  // namespace tensegrone::execute::detail
