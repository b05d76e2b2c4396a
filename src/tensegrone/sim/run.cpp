// runPlan (docs/sim.md, Executing a plan): the plan open loop on the simulated body, measured as a
// robot would, judged leg by leg with the goal's tolerance.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/physics_read.hpp"
#include "tensegrone/sim/contact_watch.hpp"
#include "tensegrone/sim/flight.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/roll.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::sim {
namespace {

// Records what the run measures: the viewer's path, and contacts with obstacles the plan did not
// expect.
struct RunWatch : Watch {
  ContactWatch contacts;
  RunTrace& trace;
  int max_samples;
  const std::atomic<bool>* stop = nullptr;
  long measures = 0;

  RunWatch(const SimBody& s, const world::World& w, const Tensegrity& b, RunTrace& t, int cap)
      : contacts(s, w, b), trace(t), max_samples(cap) {}

  void onMeasure(const MeasuredPose& pose, const Nodes& nodes) override {
    checkStop(stop);
    if (measures++ % 10 == 0 && static_cast<int>(trace.path.size()) < max_samples)
      trace.path.push_back(pose);
    contacts.check(pose, nodes, trace.unexpected_contacts);
  }
};

Pose poseOf(const RollStep& s, SurfaceId on) {
  Pose p;
  p.surface = on;
  p.face = s.face;
  p.center = s.center;
  p.rotation = s.rotation;
  return p;
}

// A hover goal in 3-D, a surface goal in the plane (the goal's tolerance is a disc there).
double distanceToGoal(const Scenario& sc, const Vec3& c) {
  if (sc.goal.on == kAir) return (c - sc.goal.position).norm();
  return (c.head<2>() - sc.goal.position.head<2>()).norm();
}

}  // namespace

RunTrace runPlan(const Scenario& scenario, const Plan& plan, const GaitTable& gait,
                 const RunSettings& settings) {
  const Tensegrity body(scenario.robot.tensegrity);
  const world::World world(scenario.world);
  const PhysicsSpec& physics = settings.physics;
  SimBody sim(scenario.world, body, physics, settings.ground_tilt_deg, settings.actuator_delay_s);
  const BodyObserver obs(body, world, physics.rod_radius_m, kFaceEpsilon * body.rodLength());
  RunTrace trace;
  trace.run = settings.run;
  trace.seed = settings.seed;
  trace.parameters = settings.parameters;
  RunWatch watch(sim, world, body, trace, settings.max_path_samples);
  watch.stop = settings.stop;
  std::map<std::pair<FaceNodes, FaceNodes>, const GaitRoll*> commands;
  for (const GaitRoll& g : gait.rolls) commands[{g.from, g.to}] = &g;
  const double tol = scenario.goal.tolerance;
  // What a landing does to the body by itself, per landing face, measured once with the nominal
  // body (what a robot would calibrate beforehand, not the run's perturbed one).
  const PhysicsSpec nominal = io::scenarioPhysics(scenario);
  std::map<FaceNodes, LandingDrift> landing_drifts;

  // Ends the run at this leg with a verdict.
  const auto finish = [&](int segment, Verdict v, double err, const std::string& why) {
    trace.legs.push_back({segment, v, err, why});
    if (trace.verdict == Verdict::kReached && v != Verdict::kReached) {
      trace.verdict = v;
      trace.reason = "segment " + std::to_string(segment) + ": " + why;
    }
  };
  bool stopped = false;
  int current = 0;
  MeasuredPose last;
  try {
    if (plan.segments.empty() || plan.segments.front().mode() != Mode::kRoll ||
        plan.segments.front().roll().steps.empty())
      throw InputError("the plan does not start with a roll segment's start pose");
    const RollSegment& first = plan.segments.front().roll();
    // The body is put where the plan starts as measured: placed rigidly, settled, measured, and
    // placed again moved by the difference (the settled shape's centre and yaw differ from the
    // rigid pose's by up to a few cm and 1.3 degrees: docs/sim.md, Rest shape).
    Pose start = poseOf(first.steps.front(), first.on);
    sim.place(start);
    settle(sim, obs, physics, 3.0);
    const MeasuredPose placed = obs.measure(sim.nodes(), sim.time());
    if (placed.face_known && placed.face == start.face) {
      const double yaw_off = (placed.yaw_deg - body.yawOf(start) * 180.0 / M_PI) * M_PI / 180.0;
      const Quat turn(Eigen::AngleAxisd(-yaw_off, Vec3::UnitZ()));
      const Vec2 centre_off = (placed.center - start.center).head<2>();
      start.rotation = turn * start.rotation;
      start.center.head<2>() -= turn.toRotationMatrix().topLeftCorner<2, 2>() * centre_off;
      sim.place(start);
    }
    settle(sim, obs, physics, 3.0, &watch);
    waitStill(sim, obs, physics, &watch);
    last = obs.measure(sim.nodes(), sim.time());
    for (std::size_t si = 0; si < plan.segments.size() && !stopped; ++si) {
      const Segment& seg = plan.segments[si];
      const int segment = static_cast<int>(si);
      current = segment;
      const std::size_t contacts_before = trace.unexpected_contacts.size();
      Vec3 planned_end;
      FaceNodes planned_face{0, 0, 0};
      if (seg.mode() == Mode::kRoll) {
        watch.contacts.surface = seg.roll().on;
        watch.contacts.flying = false;
        const auto& steps = seg.roll().steps;
        planned_end = steps.back().center;
        planned_face = steps.back().face;
        for (std::size_t k = 1; k < steps.size() && !stopped; ++k) {
          const FaceNodes from = steps[k - 1].face, to = steps[k].face;
          if (!last.face_known || last.face != from) {
            finish(segment, Verdict::kWrongFace, 0.0,
                   "step " + std::to_string(k) + " rolls from a face that is not down");
            stopped = true;
            break;
          }
          const auto it = commands.find({from, to});
          if (it == commands.end()) {
            finish(segment, Verdict::kWrongFace, 0.0,
                   "the gait table has no command for this roll");
            stopped = true;
            break;
          }
          const RollResult r = executeRoll(sim, obs, physics, *it->second, &watch);
          last = r.end;
          RollRecord rec;
          rec.segment = segment;
          rec.step = static_cast<int>(k);
          rec.planned_center = steps[k].center;
          rec.planned_yaw_deg = body.yawOf(poseOf(steps[k], seg.roll().on)) * 180.0 / M_PI;
          rec.planned_face = to;
          rec.measured = r.end;
          trace.rolls.push_back(rec);
          trace.rolled_m += (steps[k].center - steps[k - 1].center).head<2>().norm();
          if (!r.landed) {
            finish(segment, Verdict::kTimeout, 0.0,
                   "step " + std::to_string(k) + ": the planned face never came down");
            stopped = true;
          }
          if (sim.steps() > settings.max_steps) {
            finish(segment, Verdict::kTimeout, 0.0, "the run's step cap");
            stopped = true;
          }
        }
      } else {
        watch.contacts.flying = true;
        // The landing pose: the next roll segment's first step (docs/plan.md).
        std::optional<LandingTarget> landing;
        if (si + 1 < plan.segments.size() && plan.segments[si + 1].mode() == Mode::kRoll) {
          const RollSegment& next = plan.segments[si + 1].roll();
          const FaceNodes face = next.steps.front().face;
          auto [drift, fresh] = landing_drifts.try_emplace(face);
          if (fresh) drift->second = landingDrift(body, nominal, face);
          landing = LandingTarget{
              face, body.yawOf(poseOf(next.steps.front(), next.on)) * 180.0 / M_PI, drift->second};
        }
        const FlightResult f =
            executeFlight(sim, obs, physics, seg.fly(), &watch, landing ? &*landing : nullptr);
        watch.contacts.flying = false;
        last = f.landed;
        FlightRecord rec;
        rec.segment = segment;
        rec.max_tracking_error_m = f.max_error_m;
        rec.rms_tracking_error_m = f.rms_error_m;
        rec.landing_face = f.landed.face;
        rec.landed = f.landed;
        trace.flights.push_back(rec);
        planned_end = seg.fly().control_points.back();
        planned_face = si + 1 < plan.segments.size() && plan.segments[si + 1].mode() == Mode::kRoll
                           ? plan.segments[si + 1].roll().steps.front().face
                           : last.face;
        if (si + 1 < plan.segments.size() && plan.segments[si + 1].mode() == Mode::kRoll)
          watch.contacts.surface = plan.segments[si + 1].roll().on;
      }
      if (stopped) break;
      const double err = (last.center.head<2>() - planned_end.head<2>()).norm();
      if (trace.unexpected_contacts.size() > contacts_before)
        finish(segment, Verdict::kUnexpectedContact, err,
               "touched an obstacle the plan did not expect");
      else if (!last.face_known || last.face != planned_face)
        finish(segment, Verdict::kWrongFace, err, "ended on another face than planned");
      else if (err > tol)
        finish(segment, Verdict::kOffTolerance, err,
               "ended farther than the goal's tolerance from the plan");
      else
        finish(segment, Verdict::kReached, err, "");
    }
  } catch (const Unstable& e) {
    finish(current, Verdict::kUnstable, 0.0, e.what());
  }
  const MeasuredPose end = obs.measure(sim.nodes(), sim.time());
  trace.end_error_m = distanceToGoal(scenario, end.center);
  if (trace.verdict == Verdict::kReached && trace.end_error_m > tol) {
    trace.verdict = Verdict::kOffTolerance;
    trace.reason = "ended farther than the goal's tolerance from the goal";
  }
  trace.sim_s = sim.time();
  trace.steps = sim.steps();
  return trace;
}

}  // namespace tensegrone::sim
