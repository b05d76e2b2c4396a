// The closed-loop executive (docs/execute.md): execute, measure, compare, repair.
#include "tensegrone/execute/executive.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/execute/detail/repair.hpp"
#include "tensegrone/execute/robot.hpp"
#include "tensegrone/sim/body.hpp"
#include "tensegrone/sim/bspline.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::execute {
namespace {

using detail::faceText;
using detail::poseOf;
using detail::RollKey;
using detail::sortedFace;

struct Stop {
  Verdict verdict;
  std::string reason;
};

class Executive {
 public:
  Executive(const Scenario& sc, const Plan& plan, const GaitTable& gait, const sim::RunSettings& rs,
            const ExecuteSettings& es, SimRobot& robot, ClosedLoopRun& out)
      : sc_(sc),
        es_(es),
        rs_(rs),
        body_(sc.robot.tensegrity),
        repair_(sc, gait, rs.seed, es.avoid_unverified),
        robot_(robot),
        out_(out),
        todo_(plan.segments) {
    for (const GaitRoll& g : gait.rolls) commands_[{g.from, g.to}] = &g;
    for (const FaultLibrary& f : es.fault_libraries) {
      std::set<RollKey> lost;
      for (const PrimitiveLostRoll& l : f.data.lost)
        lost.insert({sortedFace(l.from), sortedFace(l.to)});
      library_lost_.push_back(std::move(lost));
    }
    WorldSpec unknown = sc.world;
    unknown.obstacles = es.unknown_obstacles;
    unknown_world_ = std::make_unique<world::World>(unknown);
    seen_.assign(es.unknown_obstacles.size(), false);
    robot_.setListener([this](double t, const Nodes& n) { onMeasure(t, n); });
    out_.executed = plan;
    out_.executed.segments.clear();
    out_.trace.closed_loop = true;
    out_.trace.run = rs.run;
    out_.trace.seed = rs.seed;
    out_.trace.parameters = rs.parameters;
  }

  void run() {
    try {
      if (todo_.empty() ||
          (todo_.front().mode() == Mode::kRoll && todo_.front().roll().steps.empty()))
        throw InputError("the plan does not start with a roll segment's start pose");
      // A plan may take off at once (a damaged body's plan that rolls nowhere): the body then
      // starts at rest at the scenario's start, where the flight's curve begins.
      const auto& st = sc_.start;
      robot_.place(todo_.front().mode() == Mode::kRoll
                       ? poseOf(todo_.front().roll().steps.front(), todo_.front().roll().on)
                       : body_.restingPose(st.on, repair_.world().surfaceHeight(st.on),
                                           canonicalFace(st.face), st.position,
                                           deg2rad(st.yaw_deg)));
      robot_.settle(3.0);
      for (si_ = 0; si_ < todo_.size() && !stop_; ++si_) {
        if (todo_[si_].mode() == Mode::kRoll)
          rollLeg();
        else
          flyLeg();
      }
    } catch (const sim::Unstable& e) {
      halt(Verdict::kUnstable, e.what());
    }
    RunTrace& t = out_.trace;
    const MeasuredPose end = measure();
    t.end_error_m = sc_.goal.on == kAir
                        ? (end.center - sc_.goal.position).norm()
                        : (end.center.head<2>() - sc_.goal.position.head<2>()).norm();
    std::string why;
    surprised(&why);  // contacts of the last roll or landing
    if (!t.unexpected_contacts.empty()) {
      // A plan's run must touch nothing it did not expect, whatever it did next.
      const ContactRecord& c = t.unexpected_contacts.front();
      t.verdict = Verdict::kUnexpectedContact;
      t.reason = "touched obstacle " + std::to_string(c.obstacle) + " (" + c.part + ") at t " +
                 std::to_string(c.t) + " s" + (stop_ ? "; then " + stop_->reason : "");
    } else if (stop_) {
      t.verdict = stop_->verdict;
      t.reason = stop_->reason;
    } else if (t.end_error_m > sc_.goal.tolerance) {
      t.verdict = Verdict::kOffTolerance;
      t.reason = "ended farther than the goal's tolerance from the goal";
    } else if (!goalFace(end)) {
      t.verdict = Verdict::kWrongFace;
      t.reason = "ended on " + faceText(end.face) + ", not on the goal's face";
    }
    t.sim_s = robot_.time() + out_.planning_s;
    t.steps = robot_.steps();
  }

 private:
  const Scenario& sc_;
  const ExecuteSettings& es_;
  const sim::RunSettings& rs_;
  Tensegrity body_;
  detail::Repairer repair_;
  std::unique_ptr<world::World> unknown_world_;
  mutable std::unique_ptr<sim::BodyObserver> obs_;
  mutable const world::World* obs_world_ = nullptr;
  SimRobot& robot_;
  ClosedLoopRun& out_;
  std::vector<Segment> todo_;
  std::size_t si_ = 0;
  std::map<RollKey, const GaitRoll*> commands_;
  std::map<RollKey, int> failures_;
  std::vector<bool> seen_;
  bool newly_seen_ = false;
  std::size_t contacts_ = 0;  // robot_.contacts() already handled
  long measures_ = 0;
  double flown_s_ = 0.0;
  int approaches_ = 0;    // final approaches made
  bool relaxed_ = false;  // the last leg repair was planned without the execution margin
  std::set<std::size_t> touchdowns_;  // robot_.contacts() that were a landing on its top
  std::optional<Stop> stop_;
  std::vector<std::set<RollKey>> library_lost_;     // each fault library's lost rolls
  std::vector<std::pair<RollKey, bool>> outcomes_;  // every roll commanded: did it miss?
  std::set<std::string> tried_;                     // suspects and faces a switch was tried on
  std::string suspects_;                            // the last suspects named
  bool seek_takeoff_ = false;  // leg repairs aim at a takeoff face (switchLibrary)
  bool sought_ = false;        // the leg's last repair was so aimed

  // After a roll: when the outcomes single out suspect faults not tried yet on this face, the
  // mission is replanned from `start` with their library (the first suspect's outcomes, every
  // suspect's lost rolls lost); without a plan the executive goes back to the intact body's
  // library. True when todo_ was replaced from si_ on.
  bool switchLibrary(const Pose& start) {
    if (library_lost_.empty() || repair_.damaged()) return false;
    const std::vector<std::size_t> s =
        detail::suspectFaults(library_lost_, outcomes_, es_.min_fault_evidence);
    if (s.empty()) return false;
    std::string names;
    std::set<RollKey> lost;
    for (std::size_t i : s) {
      names += (names.empty() ? "" : ", ") + es_.fault_libraries[i].fault;
      lost.insert(library_lost_[i].begin(), library_lost_[i].end());
    }
    suspects_ = names;
    // Once per suspects and face: from another face (a takeoff face the repairs came to) the
    // same library may give a plan.
    if (!tried_.insert(names + " on " + faceText(start.face)).second ||
        static_cast<int>(out_.trace.replans.size()) >= es_.max_replans)
      return false;
    ReplanRecord& r = record("after roll " + std::to_string(out_.trace.rolls.size()) +
                                 ": the rolls' outcomes single out " + names,
                             "mission");
    repair_.useLibrary(es_.fault_libraries[s.front()].data, lost);
    const detail::Repair m = replanMission(r, start);
    r.change = m.ok ? "the library of " + names + " (" + std::to_string(lost.size()) +
                          " lost rolls): " + m.change
                    : m.change + "; back to the intact body's library";
    if (!m.ok) {
      repair_.revertLibrary();
      // Off a takeoff face, the next repairs seek one nearby, where the same suspects are tried
      // again: with the rolls the damaged body lost, a flight is what reaches the goal.
      seek_takeoff_ = sc_.robot.can_fly && flown_s_ < sc_.robot.aerial.max_flight_s &&
                      !onTakeoffFace(start.face);
      return false;
    }
    seek_takeoff_ = false;
    return true;
  }

  // The rest of the mission replanned from `start` with the flight time left, the robot waiting at
  // rest meanwhile (recorded in r); with a plan, todo_ from si_ on is replaced by it.
  detail::Repair replanMission(ReplanRecord& r, const Pose& start) {
    const Stopwatch clock;
    detail::Repair m = repair_.mission(start, sc_.robot.aerial.max_flight_s - flown_s_);
    wait(r, clock, missionWaitSeconds(sc_));
    r.ok = m.ok;
    r.change = m.change;
    if (m.ok) {
      todo_.erase(todo_.begin() + static_cast<long>(si_), todo_.end());
      todo_.insert(todo_.end(), m.segments.begin(), m.segments.end());
    }
    return m;
  }

  bool onTakeoffFace(const FaceNodes& face) const {
    for (const FaceNodes& f : body_.takeoffFaces(sc_.robot.tensegrity))
      if (sortedFace(f) == sortedFace(face)) return true;
    return false;
  }

  // The faces the goal asks for (empty: any).
  std::vector<FaceNodes> goalFaces() const {
    if (sc_.goal.face_requirement == FaceRequirement::kTakeoff)
      return body_.takeoffFaces(sc_.robot.tensegrity);
    if (sc_.goal.face_requirement == FaceRequirement::kFace) return {sortedFace(sc_.goal.face)};
    return {};
  }

  bool goalFace(const MeasuredPose& m) const {
    const std::vector<FaceNodes> faces = goalFaces();
    if (faces.empty()) return true;
    if (!m.face_known) return false;
    for (const FaceNodes& f : faces)
      if (sortedFace(f) == sortedFace(m.face)) return true;
    return false;
  }

  // In the goal's tolerance on the goal's face (a ground goal: the last leg's end).
  bool atGoal(const MeasuredPose& m, std::string* why) const {
    const double e = (m.center.head<2>() - sc_.goal.position.head<2>()).norm();
    if (e > sc_.goal.tolerance) {
      *why = "ended " + std::to_string(e) + " m from the goal";
      return false;
    }
    if (!goalFace(m)) {
      *why = "ended on " + faceText(m.face) + ", not on the goal's face";
      return false;
    }
    return true;
  }

  // Measures on the executive's own world (rebuilt when it learnt an obstacle).
  const sim::BodyObserver& observer() const {
    if (obs_world_ != &repair_.world()) {
      obs_world_ = &repair_.world();
      obs_ = std::make_unique<sim::BodyObserver>(body_, *obs_world_, rs_.physics.rod_radius_m,
                                                 sim::kFaceEpsilon * body_.rodLength());
    }
    return *obs_;
  }

  MeasuredPose measure() const { return observer().measure(robot_.nodes(), robot_.time()); }

  // Every measurement: the viewer's path, and the sensing of obstacles the robot did not know.
  void onMeasure(double t, const Nodes& nodes) {
    if (measures_++ % 10 == 0 && static_cast<int>(out_.trace.path.size()) < rs_.max_path_samples)
      out_.trace.path.push_back(observer().measure(nodes, t));
    if (seen_.empty()) return;
    for (const Vec3& n : nodes) {
      int k = -1;
      const double d = unknown_world_->signedDistance(n, kAir, &k);
      if (k >= 0 && d <= es_.sensing_range_m && !seen_[static_cast<std::size_t>(k)]) {
        seen_[static_cast<std::size_t>(k)] = true;
        repair_.addObstacle(es_.unknown_obstacles[static_cast<std::size_t>(k)]);
        newly_seen_ = true;
      }
    }
  }

  // What the robot did not expect since the last check: an obstacle seen, or a contact felt (an
  // obstacle it did not know is then learnt by touch). Either makes it repair (docs/execute.md).
  bool surprised(std::string* why) {
    const std::vector<ContactRecord>& felt = robot_.contacts();
    const std::size_t known = sc_.world.obstacles.size();
    bool touched = false;
    for (; contacts_ < felt.size(); ++contacts_) {
      if (touchdowns_.count(contacts_)) continue;
      const ContactRecord& c = felt[contacts_];
      out_.trace.unexpected_contacts.push_back(c);
      if (!touched) *why = "touched obstacle " + std::to_string(c.obstacle) + " (" + c.part + ")";
      touched = true;
      const std::size_t k = static_cast<std::size_t>(c.obstacle);
      if (c.obstacle >= 0 && k >= known && !seen_[k - known]) {
        seen_[k - known] = true;
        repair_.addObstacle(es_.unknown_obstacles[k - known]);
      }
    }
    if (newly_seen_ && !touched) *why = "saw an obstacle it did not know";
    const bool any = touched || newly_seen_;
    newly_seen_ = false;
    return any;
  }

  void halt(Verdict v, const std::string& why) {
    if (!stop_) stop_ = Stop{v, why};
  }

  bool onPlan(const MeasuredPose& m, const RollStep& planned, SurfaceId on,
              std::string* why) const {
    if (!m.face_known) {
      *why = "no face down";
      return false;
    }
    if (sortedFace(m.face) != sortedFace(planned.face)) {
      *why = "face " + faceText(m.face) + " down, planned " + faceText(planned.face);
      return false;
    }
    const double e = (m.center.head<2>() - planned.center.head<2>()).norm();
    if (e > es_.tolerance.center_m) {
      *why = "centre " + std::to_string(e) + " m from the plan";
      return false;
    }
    const double yaw = body_.yawOf(poseOf(planned, on)) * 180.0 / M_PI;
    if (sim::angleDiffDeg(yaw, m.yaw_deg) > es_.tolerance.yaw_deg) {
      *why = "yaw " + std::to_string(sim::angleDiffDeg(yaw, m.yaw_deg)) + " deg from the plan";
      return false;
    }
    return true;
  }

  // The measured pose snapped to the resting pose on the face that is down (docs/execute.md).
  Pose snapped(const MeasuredPose& m, SurfaceId on, double surface_z) const {
    return body_.restingPose(on, surface_z, sortedFace(m.face), m.center.head<2>(),
                             m.yaw_deg * M_PI / 180.0);
  }

  RollStep stepOf(const Pose& p, double t, const std::string& primitive) const {
    return RollStep{t, primitive, sortedFace(p.face), p.center, p.rotation};
  }

  ReplanRecord& record(const std::string& why, const std::string& scope) {
    ReplanRecord r;
    r.t = robot_.time() + out_.planning_s;
    r.segment = static_cast<int>(out_.executed.segments.size());
    r.why = why;
    r.scope = scope;
    out_.trace.replans.push_back(r);
    return out_.trace.replans.back();
  }

  // The robot waits a fixed slot at rest (the simulated time stays deterministic); the measured
  // CPU time goes to the trace's timing only.
  void wait(ReplanRecord& r, const Stopwatch& clock, double slot_s) {
    r.planning_ms = clock.cpuMs();
    r.wait_s = slot_s;
    out_.planning_s += slot_s;
  }

  // Repairs after a miss: the leg, else the mission, else stop at rest with the reason.
  // Returns false when the executive stops, or a mission replan replaced todo_ from si_ on.
  // `next`: the index in planned.steps of the next planned step (a local repair rejoins from it).
  bool repair(RollSegment& planned, const Pose& start, const std::string& why, bool* mission,
              std::size_t next) {
    *mission = false;
    if (static_cast<int>(out_.trace.replans.size()) >= es_.max_replans) {
      halt(Verdict::kTimeout,
           "stopped at rest after " + std::to_string(es_.max_replans) + " replans (" + why + ")");
      return false;
    }
    const bool last = si_ + 1 == todo_.size();
    detail::LegRequest q;
    q.on = planned.on;
    q.start = start;
    q.takeoff = si_ + 1 < todo_.size() && todo_[si_ + 1].mode() == Mode::kFly;
    q.goal = last ? Vec2(sc_.goal.position.head<2>()) : Vec2(planned.steps.back().center.head<2>());
    // The last leg's repairs aim well inside the goal's disc: the next rolls scatter by a few cm.
    q.tolerance = last ? 0.6 * sc_.goal.tolerance
                       : std::max(es_.tolerance.center_m, 0.5 * sc_.goal.tolerance);
    if (last && !q.takeoff) q.faces = goalFaces();
    q.margin = es_.execution_margin;
    if (es_.local_repair && next < planned.steps.size())
      q.ahead.assign(planned.steps.begin() + static_cast<long>(next), planned.steps.end());
    if (seek_takeoff_ && onTakeoffFace(start.face)) seek_takeoff_ = false;  // found one
    if (seek_takeoff_) {  // the suspects' library gave no plan from here (switchLibrary)
      q.takeoff = true;
      q.goal = start.center.head<2>();
      q.tolerance = es_.seek_takeoff_m;
      q.faces.clear();
      q.ahead.clear();
    }
    {
      ReplanRecord& r = record(why, "leg");
      const Stopwatch clock;
      const detail::Repair leg = repair_.leg(q, robot_.time());
      wait(r, clock, es_.leg_wait_s);
      r.ok = leg.ok;
      r.change = leg.ok
                     ? std::to_string(planned.steps.size() - 1) + " planned rolls -> " + leg.change
                     : leg.change;
      if (seek_takeoff_) r.change += " (to a takeoff face, for the suspects' library)";
      sought_ = leg.ok && seek_takeoff_;
      if (leg.ok) {
        planned.steps = leg.steps;
        relaxed_ = !leg.with_margin;
        return true;
      }
    }
    if (replanMission(record(why, "mission"), start).ok) {
      *mission = true;
      return false;
    }
    stopNoPlan(why);
    return false;
  }

  void stopNoPlan(const std::string& why) {
    record("no plan reaches the goal from here", "none");
    std::string lost;
    for (const RollKey& k : repair_.failed())
      lost += " " + faceText(k.first) + "->" + faceText(k.second);
    halt(Verdict::kWrongFace, "stopped at rest: no plan reaches the goal (" + why + ")" +
                                  (lost.empty() ? "" : "; lost rolls:" + lost) +
                                  (suspects_.empty() ? "" : "; suspects: " + suspects_));
  }

  // A leg re-aimed at a takeoff face near the body (switchLibrary) ended there, not at the leg's
  // end (the next flight's start, or the goal): the rest of the mission is replanned from here.
  // True when it was.
  bool replanAfterSeek(const Pose& start) {
    if (!sought_) return false;
    sought_ = seek_takeoff_ = false;
    const std::string why = "on a takeoff face away from the leg's end";
    if (!replanMission(record(why, "mission"), start).ok) {
      stopNoPlan(why);
      return true;
    }
    --si_;  // the loop's ++ brings it to the new plan's first segment
    return true;
  }

  void appendExecuted(const RollSegment& done) {
    auto& segs = out_.executed.segments;
    if (!segs.empty() && segs.back().mode() == Mode::kRoll && segs.back().roll().on == done.on) {
      auto& steps = segs.back().roll().steps;
      steps.insert(steps.end(), done.steps.begin() + 1, done.steps.end());
    } else {
      segs.push_back(done);
    }
  }

  // A rolling leg, roll by roll: measure after each, repair when off the plan.
  void rollLeg() {
    RollSegment planned = todo_[si_].roll();
    const double surface_z =
        body_.worldNodes(poseOf(planned.steps.front(), planned.on))[planned.steps.front().face[0]]
            .z();
    RollSegment done;
    done.on = planned.on;
    sought_ = false;
    robot_.expectSupport(planned.on);
    MeasuredPose m = measure();
    if (!m.face_known) {  // still moving (after a landing): give it time
      robot_.settle(2.0);
      m = measure();
    }
    if (!m.face_known) return halt(Verdict::kWrongFace, "stopped: no face down to start from");
    done.steps.push_back(stepOf(snapped(m, planned.on, surface_z), m.t, "start"));
    std::string why;
    bool mission = false;
    const bool on_plan = onPlan(m, planned.steps.front(), planned.on, &why);
    if (surprised(&why) || !on_plan) {
      if (!repair(planned, snapped(m, planned.on, surface_z), "leg start: " + why, &mission, 1)) {
        appendExecuted(done);
        if (mission) --si_;  // the loop's ++ brings it back to the new plan's first segment
        return;
      }
    }
    std::size_t k = 1;
    const bool last_leg = si_ + 1 == todo_.size() && sc_.goal.on != kAir;
    for (;;) {
      while (k < planned.steps.size()) {
        const FaceNodes from = planned.steps[k - 1].face, to = planned.steps[k].face;
        const auto it = commands_.find({from, to});
        if (it != commands_.end() && !repair_.rollClear(snapped(m, planned.on, surface_z), to,
                                                        relaxed_ ? 0.0 : es_.execution_margin)) {
          // Where the body really is, the next roll would pass closer than the clearance plus
          // the margin (the real roll sweeps wider than the rigid one).
          why = "the roll onto " + faceText(to) + " from the measured pose is not clear";
        } else if (it == commands_.end()) {
          repair_.loseRoll({from, to});
          why = "the gait table has no command for " + faceText(from) + "->" + faceText(to);
        } else {
          robot_.roll(*it->second);
          m = measure();
          RollRecord rec;
          rec.segment = static_cast<int>(out_.executed.segments.size());
          rec.step = static_cast<int>(done.steps.size());
          rec.planned_center = planned.steps[k].center;
          rec.planned_yaw_deg = body_.yawOf(poseOf(planned.steps[k], planned.on)) * 180.0 / M_PI;
          rec.planned_face = to;
          rec.measured = m;
          out_.trace.rolls.push_back(rec);
          if (!m.face_known) {
            robot_.settle(2.0);
            m = measure();
          }
          if (!m.face_known) {
            appendExecuted(done);
            return halt(Verdict::kWrongFace, "stopped: no face down after a roll");
          }
          const bool moved = sortedFace(m.face) != sortedFace(from);
          if (moved) {
            const Pose p = snapped(m, planned.on, surface_z);
            out_.trace.rolled_m += (p.center - done.steps.back().center).head<2>().norm();
            done.steps.push_back(stepOf(p, m.t, planned.steps[k].primitive));
          }
          // A command that keeps missing its face: a cable that no longer pulls or moves (a
          // fault), or a roll this body cannot make here.
          const bool missed = sortedFace(m.face) != sortedFace(to);
          if (missed && ++failures_[{from, to}] >= es_.max_failures_per_roll)
            repair_.loseRoll({from, to});
          outcomes_.push_back({{sortedFace(from), sortedFace(to)}, missed});
          if (switchLibrary(snapped(m, planned.on, surface_z))) {
            appendExecuted(done);
            --si_;  // the loop's ++ brings it to the new plan's first segment
            return;
          }
          const bool on_plan = onPlan(m, planned.steps[k], planned.on, &why);
          if (!surprised(&why) && on_plan) {
            ++k;
            continue;
          }
        }
        if (robot_.steps() > rs_.max_steps) {
          appendExecuted(done);
          return halt(Verdict::kTimeout, "the run's step cap");
        }
        const Pose start = snapped(m, planned.on, surface_z);
        // The body is at planned step k when it rolled as planned but is off (or about to roll
        // into an obstacle), else still at k - 1: either way step k + 1 is the next to rejoin.
        const bool rolled = sortedFace(m.face) == sortedFace(to);
        if (!repair(planned, start,
                    "after roll " + std::to_string(out_.trace.rolls.size()) + ": " + why, &mission,
                    rolled ? k + 1 : k)) {
          appendExecuted(done);
          if (mission) --si_;
          return;
        }
        k = 1;
      }
      // The final approach: the last roll's scatter after the last check can leave the body
      // outside the goal's disc or on another face; repair to the goal again, a bounded number of
      // times (docs/execute.md).
      if (!last_leg || sought_ || atGoal(m, &why) || approaches_ >= es_.max_final_approaches) break;
      ++approaches_;
      if (!repair(planned, snapped(m, planned.on, surface_z), "final approach: " + why, &mission,
                  planned.steps.size())) {
        appendExecuted(done);
        if (mission) --si_;
        return;
      }
      k = 1;
    }
    appendExecuted(done);
    if (replanAfterSeek(snapped(m, planned.on, surface_z))) return;
    const double err = (m.center.head<2>() - planned.steps.back().center.head<2>()).norm();
    out_.trace.legs.push_back(
        {static_cast<int>(out_.executed.segments.size()) - 1,
         err > sc_.goal.tolerance ? Verdict::kOffTolerance : Verdict::kReached, err, ""});
  }

  // A flight ends touching down on the top the next leg rolls on: a rod on that top, at its
  // height, is the landing the plan expects, not a contact (the watch counts anything in flight).
  void expectTouchdown(std::size_t before) {
    if (si_ + 1 >= todo_.size() || todo_[si_ + 1].mode() != Mode::kRoll) return;
    const SurfaceId on = todo_[si_ + 1].roll().on;
    const world::Surface* top = repair_.world().surface(on);
    if (on == kGround || top == nullptr) return;
    const std::size_t known = sc_.world.obstacles.size();
    const double near = 0.05 + rs_.physics.rod_radius_m;
    for (std::size_t i = before; i < robot_.contacts().size(); ++i) {
      const ContactRecord& c = robot_.contacts()[i];
      if (c.obstacle >= 0 && static_cast<std::size_t>(c.obstacle) < known &&
          repair_.world().surfaceOfObstacle(c.obstacle) == on &&
          std::abs(c.where.z() - top->height) <= near)
        touchdowns_.insert(i);
    }
  }

  // A flight from the actual takeoff pose: its curve's start moved onto the measured centre, the
  // offset fading out along the control points (the landing stays where it was planned).
  void flyLeg() {
    FlySegment f = todo_[si_].fly();
    const MeasuredPose m = measure();
    const Vec3 offset = m.center - f.control_points.front();
    const std::size_t n = f.control_points.size();
    if (offset.norm() > 1e-3 && n > 1) {
      detail::moveFlightStart(f, offset);
      bool clear = true;
      for (std::size_t i = 1; i < n; ++i)
        clear = clear && repair_.world().segmentClear(f.control_points[i - 1], f.control_points[i],
                                                      body_.boundingRadius());
      if (offset.head<2>().norm() > es_.tolerance.center_m || !clear) {
        ReplanRecord& r = record(
            "takeoff " + std::to_string(offset.norm()) + " m from the flight's start", "flight");
        r.ok = clear;
        r.change = clear ? "curve start moved onto the measured takeoff centre"
                         : "the moved curve is not clear";
      }
    }
    f.t0 = m.t;
    const std::size_t before = robot_.contacts().size();
    robot_.fly(f);
    expectTouchdown(before);
    flown_s_ += sim::flightDuration(f);
    const MeasuredPose landed = measure();
    FlightRecord rec;
    rec.segment = static_cast<int>(out_.executed.segments.size());
    rec.max_tracking_error_m = robot_.lastFlightMaxError();
    rec.rms_tracking_error_m = robot_.lastFlightRmsError();
    rec.landing_face = landed.face;
    rec.landed = landed;
    out_.trace.flights.push_back(rec);
    out_.executed.segments.push_back(f);
    const double err = (landed.center.head<2>() - f.control_points.back().head<2>()).norm();
    out_.trace.legs.push_back(
        {rec.segment, err > sc_.goal.tolerance ? Verdict::kOffTolerance : Verdict::kReached, err,
         ""});
  }
};

}  // namespace

double missionWaitSeconds(const Scenario& sc) { return detail::missionDeadline(sc); }

double defaultSensingRange(const Scenario& sc) {
  const AerialLimits& a = sc.robot.aerial;
  return a.max_vel * a.max_vel / (2.0 * a.max_acc) + a.clearance +
         Tensegrity(sc.robot.tensegrity).boundingRadius();
}

double sensingRange(const Scenario& sc) {
  return sc.robot.sensing.range_m > 0.0 ? sc.robot.sensing.range_m : defaultSensingRange(sc);
}

ClosedLoopRun runClosedLoop(const Scenario& scenario, const Plan& plan, const GaitTable& gait,
                            const sim::RunSettings& run, const ExecuteSettings& settings) {
  WorldSpec world = scenario.world;
  world.obstacles.insert(world.obstacles.end(), settings.unknown_obstacles.begin(),
                         settings.unknown_obstacles.end());
  SimRobot robot(scenario, world, run, settings.faults);
  ClosedLoopRun out;
  Executive(scenario, plan, gait, run, settings, robot, out).run();
  out.executed.executed = true;
  out.executed.cost = PlanCost{};
  for (const Segment& g : out.executed.segments) {
    if (g.mode() == Mode::kFly) {
      ++out.executed.cost.flights;
      continue;
    }
    const auto& st = g.roll().steps;
    out.executed.cost.rolls += static_cast<int>(st.size()) - 1;
    for (std::size_t k = 1; k < st.size(); ++k)
      out.executed.cost.roll_length_m += (st[k].center - st[k - 1].center).head<2>().norm();
  }
  out.executed.cost.duration_s = out.trace.sim_s;
  return out;
}

}  // namespace tensegrone::execute
