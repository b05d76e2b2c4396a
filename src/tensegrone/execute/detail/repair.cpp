#include "tensegrone/execute/detail/repair.hpp"

#include <algorithm>
#include <climits>
#include <sstream>

#include "tensegrone/core/termination.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/rolling/collision.hpp"
#include "tensegrone/rolling/rolling_planner.hpp"
#include "tensegrone/sim/bspline.hpp"
#include "tensegrone/sim/observer.hpp"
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

void moveFlightStart(FlySegment& f, const Vec3& offset) {
  // The start's cluster of equal points (the curve starts at rest) moves whole, the landing's
  // stays; between them the offset fades linearly.
  const std::size_t n = f.control_points.size();
  const double a = f.degree, b = static_cast<double>(n) - 1.0 - f.degree;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    const double w = b > a ? std::clamp((b - x) / (b - a), 0.0, 1.0) : (x <= a ? 1.0 : 0.0);
    f.control_points[i] += w * offset;
  }
  for (FlySample& s : f.samples) {
    s.p = sim::flightCurve(f, s.t, 0);
    s.v = sim::flightCurve(f, s.t, 1);
    s.a = sim::flightCurve(f, s.t, 2);
  }
}

std::vector<std::size_t> suspectFaults(const std::vector<std::set<RollKey>>& lost,
                                       const std::vector<std::pair<RollKey, bool>>& outcomes,
                                       int min_evidence) {
  std::vector<int> best(lost.size(), INT_MIN);
  int top = INT_MIN;
  for (std::size_t i = 0; i < lost.size(); ++i) {
    int sum = 0;
    std::set<RollKey> missed_once;  // in the suffix: a roll's misses count once
    for (std::size_t j = outcomes.size(); j-- > 0;) {
      const RollKey& key = outcomes[j].first;
      const bool listed = lost[i].count(key) > 0;
      const bool missed = outcomes[j].second;
      if (!missed)
        sum -= listed ? 1 : 0;
      else if (missed_once.insert(key).second)
        sum += listed ? 1 : -1;
      if (missed) best[i] = std::max(best[i], sum);
    }
    top = std::max(top, best[i]);
  }
  std::vector<std::size_t> out;
  if (top < min_evidence) return out;
  // Ties: the fewest landings, over the whole run, of rolls the library lists as lost (the rolls
  // made between the fault and the first miss are the damaged body's too).
  std::vector<int> landed(lost.size(), 0);
  int fewest = INT_MAX;
  for (std::size_t i = 0; i < best.size(); ++i) {
    if (best[i] != top) continue;
    for (const auto& [key, missed] : outcomes) landed[i] += !missed && lost[i].count(key) ? 1 : 0;
    fewest = std::min(fewest, landed[i]);
  }
  for (std::size_t i = 0; i < best.size(); ++i)
    if (best[i] == top && landed[i] == fewest) out.push_back(i);
  return out;
}

double missionDeadline(const Scenario& sc) { return std::max(1.0, sc.planner.time_limit_s); }

Repairer::Repairer(const Scenario& sc, const GaitTable& gait, std::uint64_t seed,
                   bool avoid_unverified)
    : sc_(sc),
      body_(sc.robot.tensegrity),
      spec_(sc.world),
      library_(PrimitiveLibrary::fromSpec(body_, sc.robot.tensegrity)),
      rng_(sc.planner.seed ^ (seed * 0x9E3779B97F4A7C15ULL), 7) {
  for (const GaitRoll& g : gait.rolls) {
    const RollKey k{sortedFace(g.from), sortedFace(g.to)};
    commands_.insert(k);
    if (avoid_unverified && !g.verified) lost_.insert(k);
  }
  // A roll without a command cannot be made: the library plans without it from the start.
  for (const Roll& r : body_.rolls()) {
    const RollKey k{sortedFace(body_.faces()[r.from]), sortedFace(body_.faces()[r.to])};
    if (!commands_.count(k)) lost_.insert(k);
  }
  takeoff_ = body_.takeoffFaces(sc.robot.tensegrity);
  rebuild();
}

Repairer::~Repairer() = default;

void Repairer::rebuild() {
  collision_.clear();
  known_ = std::make_unique<world::World>(spec_);
  std::vector<std::pair<int, int>> lost;
  for (const RollKey& k : lost_)
    lost.emplace_back(body_.faceIndex(k.first), body_.faceIndex(k.second));
  rolling_ = std::make_unique<rolling::RollingPlanner>(
      *known_, body_, sc_.robot.tensegrity, sc_.planner.rolling, library_.withoutRolls(lost));
  stale_ = false;
}

void Repairer::useLibrary(const PrimitiveData& data, const std::set<RollKey>& lost) {
  if (!damaged_) intact_lost_ = lost_;
  TensegritySpec ts = sc_.robot.tensegrity;
  ts.primitives = data.file;
  ts.primitives_data = data;
  library_ = PrimitiveLibrary::fromSpec(body_, ts);
  damaged_ = data;
  lost_.insert(lost.begin(), lost.end());
  stale_ = true;
}

void Repairer::revertLibrary() {
  if (!damaged_) return;
  library_ = PrimitiveLibrary::fromSpec(body_, sc_.robot.tensegrity);
  damaged_.reset();
  lost_ = intact_lost_;
  lost_.insert(failed_.begin(), failed_.end());
  stale_ = true;
}

void Repairer::addObstacle(const Obstacle& o) {
  spec_.obstacles.push_back(o);
  stale_ = true;
}

bool Repairer::usesLostRoll(const std::vector<RollStep>& steps) const {
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const RollKey key{sortedFace(steps[k - 1].face), sortedFace(steps[k].face)};
    if (lost_.count(key) || !commands_.count(key)) return true;
  }
  return false;
}

const rolling::RollingCollision& Repairer::collision(SurfaceId on, double margin) {
  auto& c = collision_[{on, margin}];
  if (c == nullptr)
    c = std::make_unique<rolling::RollingCollision>(
        *known_, body_, on, sc_.robot.tensegrity.clearance + std::max(0.0, margin));
  return *c;
}

bool Repairer::rollClear(const Pose& from, const FaceNodes& to, double margin) {
  if (stale_) rebuild();
  const int f = body_.faceIndex(to);
  return f >= 0 && collision(from.surface, margin).rollValid(from, f);
}

namespace {

std::vector<RollStep> stepsOf(const rolling::RollResult& res, double t) {
  std::vector<RollStep> steps;
  for (const rolling::RolledStep& s : res.steps)
    steps.push_back(
        RollStep{t, s.primitive, sortedFace(s.pose.face), s.pose.center, s.pose.rotation});
  return steps;
}

}  // namespace

Repair Repairer::rejoin(const LegRequest& q, double t) {
  Repair r;
  // Every sequence of up to kDepth exact rolls from the measured pose (3 per face: at most 3^7
  // poses, cheap without collision checks), matched against the next kWindow planned steps (not
  // the leg's last: the whole-leg repair keeps the leg's end constraints). The candidates, fewest
  // rolls to the leg's end first, are checked roll by roll with the clearance plus the margin
  // until one is clear.
  constexpr int kDepth = 7;
  constexpr std::size_t kWindow = 12;
  const std::size_t window = std::min(kWindow, q.ahead.size() > 0 ? q.ahead.size() - 1 : 0);
  if (window == 0) return r;
  struct Node {
    Pose pose;
    int parent;
    int depth;
  };
  std::vector<Node> nodes{{q.start, -1, 0}};
  nodes.front().pose.face = sortedFace(q.start.face);
  std::vector<int> faces(window);
  std::vector<double> yaws(window);
  for (std::size_t j = 0; j < window; ++j) {
    faces[j] = body_.faceIndex(q.ahead[j].face);
    yaws[j] = body_.yawOf(poseOf(q.ahead[j], q.on)) * 180.0 / M_PI;
  }
  struct Candidate {
    std::size_t rolls;  // to the leg's end
    double error;       // m from the planned step
    int node;
    std::size_t j;
    bool operator<(const Candidate& o) const {
      return rolls != o.rolls ? rolls < o.rolls : error < o.error;
    }
  };
  std::vector<Candidate> found;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].depth >= kDepth) continue;
    const int from = body_.faceIndex(nodes[i].pose.face);
    for (const Neighbour& nb : body_.neighbours(from)) {
      const RollKey key{sortedFace(body_.faces()[from]), sortedFace(body_.faces()[nb.face])};
      if (lost_.count(key) || !commands_.count(key)) continue;
      Pose p = body_.roll(nodes[i].pose, nb.face);
      p.face = sortedFace(p.face);
      nodes.push_back({p, static_cast<int>(i), nodes[i].depth + 1});
      const int n = static_cast<int>(nodes.size()) - 1;
      for (std::size_t j = 0; j < window; ++j) {
        if (faces[j] != nb.face) continue;
        const double e = (p.center - q.ahead[j].center).head<2>().norm();
        if (e > q.rejoin_m) continue;
        if (sim::angleDiffDeg(body_.yawOf(p) * 180.0 / M_PI, yaws[j]) > q.rejoin_yaw_deg) continue;
        found.push_back(
            {nodes[static_cast<std::size_t>(n)].depth + (q.ahead.size() - 1 - j), e, n, j});
      }
    }
  }
  std::sort(found.begin(), found.end());
  const rolling::RollingCollision& wide = collision(q.on, q.margin);
  for (const Candidate& c : found) {
    std::vector<int> chain;
    for (int n = c.node; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent) chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    bool clear = true;
    for (std::size_t k = 1; k < chain.size() && clear; ++k)
      clear = wide.rollValid(nodes[static_cast<std::size_t>(chain[k - 1])].pose,
                             body_.faceIndex(nodes[static_cast<std::size_t>(chain[k])].pose.face));
    if (!clear) continue;
    std::vector<RollStep> steps;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const Pose& p = nodes[static_cast<std::size_t>(chain[k])].pose;
      const Roll* roll =
          k == 0 ? nullptr
                 : body_.findRoll(
                       body_.faceIndex(nodes[static_cast<std::size_t>(chain[k - 1])].pose.face),
                       body_.faceIndex(p.face));
      steps.push_back(RollStep{t, roll != nullptr ? toString(roll->kind) : "start", p.face,
                               p.center, p.rotation});
    }
    const std::size_t rolls = steps.size() - 1;
    steps.insert(steps.end(), q.ahead.begin() + static_cast<long>(c.j) + 1, q.ahead.end());
    r.ok = true;
    r.change = std::to_string(rolls) + " rolls rejoining the plan " + std::to_string(c.j + 1) +
               " rolls ahead, " + std::to_string(steps.size() - 1) + " in all";
    r.steps = std::move(steps);
    return r;
  }
  return r;
}

Repair Repairer::leg(const LegRequest& q, double t) {
  if (stale_) rebuild();
  if (!q.ahead.empty()) {
    Repair local = rejoin(q, t);
    if (local.ok) return local;
  }
  rolling::RollRequest req;
  req.surface = q.on;
  req.start = q.start;
  req.goal = q.goal;
  req.tolerance = q.tolerance;
  req.post_pass = false;
  // The rest of the old leg guides stage 1 (it kept the clearance from the planned poses): without
  // it stage 1 can spend its budget where the execution margin narrows a gap the plan passed, and
  // the last resort then takes a fifth of a second (docs/benchmarks.md, Closed loop).
  for (const RollStep& s : q.ahead) req.guide.push_back(s.center);
  if (q.takeoff)
    req.final_faces = takeoff_;
  else
    req.final_faces = q.faces;
  Repair r;
  // A few random streams, for a path that uses no lost roll (docs/execute.md); the execution
  // margin first, then without it (a measured start closer than the margin to an obstacle).
  for (int attempt = 0; attempt < 4 && !r.ok; ++attempt) {
    req.extra_clearance = attempt < 3 ? q.margin : 0.0;
    const rolling::RollResult res = rolling_->plan(req, rng_, Termination());
    ++r.attempts;
    r.stages = "stage 1 " + std::to_string(res.stage1_iterations) + " iterations, stage 2 " +
               std::to_string(res.stage2_iterations) + ", reference expansions " +
               std::to_string(res.reference_expansions) +
               (res.fallback_used ? ", last resort ran" : "");
    if (!res.ok()) {
      r.change = "rolling planner: " + res.reason;
      r.failed.push_back(r.change);
      continue;
    }
    std::vector<RollStep> steps = stepsOf(res, t);
    if (usesLostRoll(steps)) {
      r.change = "every repair found uses a lost roll";
      r.failed.push_back(r.change);
      continue;
    }
    r.ok = true;
    r.with_margin = req.extra_clearance > 0.0 || q.margin <= 0.0;
    r.change = std::to_string(steps.size() - 1) + " rolls" + (r.with_margin ? "" : " (no margin)");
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
  // Plan around the lost rolls (docs/execute.md, Faults): the joint planner's library is the
  // scenario's with them listed as lost, as a damaged body's calibrated library lists its own.
  // After a switch, the damaged body's library is the scenario's (its rolls' outcomes too).
  auto& ts = s.robot.tensegrity;
  if (damaged_) {
    ts.primitives = damaged_->file;
    ts.primitives_data = *damaged_;
  }
  if (!lost_.empty()) {
    PrimitiveData d = ts.primitives_data ? *ts.primitives_data : PrimitiveData{};
    if (!ts.primitives_data) {
      d.file = "the executive's lost rolls";
      ts.primitives = d.file;
    }
    std::set<RollKey> listed;
    for (const PrimitiveLostRoll& l : d.lost) listed.insert({sortedFace(l.from), sortedFace(l.to)});
    for (const RollKey& k : lost_) {
      if (listed.count(k)) continue;
      PrimitiveLostRoll l;
      l.from = k.first;
      l.to = k.second;
      d.lost.push_back(l);
    }
    ts.primitives_data = std::move(d);
  }
  Repair r;
  const planner::JointPlanner jp(s);
  const planner::PlanOutcome o = jp.plan(Termination::afterSeconds(missionDeadline(sc_)));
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
