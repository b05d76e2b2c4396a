#include "tensegrone/sim/calibrate.hpp"

#include <cmath>

#include "tensegrone/core/error.hpp"
#include "tensegrone/sim/body.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/roll.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::sim {
namespace {

constexpr int kMaxSamples = 10000;
constexpr double kSettleS = 3.0;

double wrapDeg(double d) {
  d = std::remainder(d, 360.0);
  return d <= -180.0 ? d + 360.0 : d;
}

double stddev(const std::vector<double>& v, double mean) {
  if (v.size() < 2) return 0.0;
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

const GaitRoll* arrivalFor(const GaitTable& gait, const GaitRoll& roll) {
  const FaceNodes from = canonicalFace(roll.from), to = canonicalFace(roll.to);
  // From a closed face first: a body placed on an open face can rest in another shape than after
  // a roll onto it, and the arrival starts placed (docs/sim.md, Calibrating primitives).
  const auto closed = [](const FaceNodes& f) {
    return Tensegrity::isCable(f[0], f[1]) && Tensegrity::isCable(f[1], f[2]) &&
           Tensegrity::isCable(f[0], f[2]);
  };
  const GaitRoll* open = nullptr;
  for (const GaitRoll& g : gait.rolls) {
    if (!g.verified || canonicalFace(g.to) != from || canonicalFace(g.from) == to) continue;
    if (closed(g.from)) return &g;
    if (!open) open = &g;
  }
  return open;
}

RollSample sampleRoll(const Scenario& scenario, const GaitRoll& roll, const RunSettings& s,
                      const GaitRoll* arrive, const BodyFaults& faults) {
  const Tensegrity body(scenario.robot.tensegrity);
  WorldSpec flat;
  flat.bounds = Aabb{Vec3(-50, -50, 0), Vec3(50, 50, 10)};
  const world::World world(flat);
  SimBody sim(flat, body, s.physics, s.ground_tilt_deg, s.actuator_delay_s);
  // Before the first place(): a stuck cable then holds the rest shape's length (place sets it).
  for (int c : faults.broken) sim.breakCable(c);
  for (int c : faults.stuck) sim.jamCable(c);
  const BodyObserver obs(body, world, s.physics.rod_radius_m, kFaceEpsilon * body.rodLength());
  const FaceNodes from = canonicalFace(roll.from);
  RollSample out;
  try {
    if (arrive) {
      sim.place(body.restingPose(kGround, 0.0, arrive->from, Vec2::Zero(), 0.0));
      if (settle(sim, obs, s.physics, kSettleS)) {
        const RollResult a = executeRoll(sim, obs, s.physics, *arrive);
        out.arrived = a.landed && a.settled && a.end.face_known && a.end.face == from;
      }
    }
    if (!out.arrived) {
      sim.place(body.restingPose(kGround, 0.0, roll.from, Vec2::Zero(), 0.0));
      if (!settle(sim, obs, s.physics, kSettleS)) {
        out.reason = "did not come to rest on from";
        return out;
      }
      waitStill(sim, obs, s.physics);
    }
    const MeasuredPose before = obs.measure(sim.nodes(), sim.time());
    const RollResult r = executeRoll(sim, obs, s.physics, roll);
    out.duration_s = r.seconds;
    out.landed = r.landed && r.settled && r.end.face_known && r.end.face == roll.to;
    if (!out.landed) {
      out.reason = r.end.face_known ? "came to rest on another face" : "did not come to rest";
      return out;
    }
    // The frame of docs/primitives.md: origin at the centre's projection before, x along its yaw.
    const double yaw = before.yaw_deg * M_PI / 180.0;
    const Vec2 d = (r.end.center - before.center).head<2>();
    out.displacement = Vec2(std::cos(yaw) * d.x() + std::sin(yaw) * d.y(),
                            -std::sin(yaw) * d.x() + std::cos(yaw) * d.y());
    out.yaw_change_deg = wrapDeg(r.end.yaw_deg - before.yaw_deg);
  } catch (const Unstable& e) {
    out.landed = false;
    out.reason = std::string("unstable: ") + e.what();
  }
  return out;
}

CalibratedRoll aggregate(const GaitRoll& roll, const std::vector<RollSample>& samples) {
  CalibratedRoll c;
  c.from = roll.from;
  c.to = roll.to;
  c.samples = static_cast<int>(samples.size());
  std::vector<double> dx, dy, dur;
  double sin_sum = 0.0, cos_sum = 0.0;
  for (const RollSample& s : samples) {
    if (!s.landed) continue;
    ++c.landed;
    dx.push_back(s.displacement.x());
    dy.push_back(s.displacement.y());
    dur.push_back(s.duration_s);
    sin_sum += std::sin(s.yaw_change_deg * M_PI / 180.0);
    cos_sum += std::cos(s.yaw_change_deg * M_PI / 180.0);
  }
  if (c.landed == 0) return c;
  c.mean = Vec2(mean(dx), mean(dy));
  c.spread = Vec2(stddev(dx, c.mean.x()), stddev(dy, c.mean.y()));
  c.duration_s = mean(dur);
  c.duration_spread_s = stddev(dur, c.duration_s);
  c.dyaw_deg = wrapDeg(std::atan2(sin_sum, cos_sum) * 180.0 / M_PI);
  std::vector<double> diffs;
  for (const RollSample& s : samples) {
    if (s.landed) diffs.push_back(wrapDeg(s.yaw_change_deg - c.dyaw_deg));
  }
  c.dyaw_spread_deg = stddev(diffs, 0.0);
  return c;
}

std::vector<CalibratedRoll> calibrate(const Scenario& scenario, const GaitTable& gait,
                                      const PhysicsSpec& nominal, const CalibrationSettings& s,
                                      const SampleRollFn& sample) {
  if (s.samples < 1 || s.samples > kMaxSamples) {
    throw InputError("--samples must be from 1 to " + std::to_string(kMaxSamples) + ", got " +
                     std::to_string(s.samples));
  }
  std::vector<CalibratedRoll> out;
  const int total = static_cast<int>(gait.rolls.size()) * s.samples;
  int done = 0;
  for (std::size_t r = 0; r < gait.rolls.size(); ++r) {
    std::vector<RollSample> samples;
    for (int j = 0; j < s.samples; ++j) {
      const int run = 60 * j + static_cast<int>(r) + 1;
      samples.push_back(sample(scenario, gait.rolls[r], drawRun(nominal, s.perturb, s.seed, run),
                               arrivalFor(gait, gait.rolls[r]), s.faults));
      if (s.progress) s.progress(++done, total);
    }
    out.push_back(aggregate(gait.rolls[r], samples));
  }
  return out;
}

bool keptWithFaults(const CalibratedRoll& roll) {
  return roll.samples > 0 && roll.landed == roll.samples;
}

}  // namespace tensegrone::sim
