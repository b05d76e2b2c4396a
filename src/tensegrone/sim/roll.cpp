#include "tensegrone/sim/roll.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrone::sim {
namespace {

// One measurement period: kMeasureEvery steps, then a measurement handed to the watch.
MeasuredPose advance(SimBody& sim, const BodyObserver& obs, Watch* watch, Nodes& nodes) {
  for (int i = 0; i < kMeasureEvery; ++i) sim.step();
  nodes = sim.nodes();
  const MeasuredPose m = obs.measure(nodes, sim.time());
  if (watch) watch->onMeasure(m, nodes);
  return m;
}

// Steps until every node has been slower than `speed` for `hold` seconds, or max_s passed.
bool restBelow(SimBody& sim, const BodyObserver& obs, double speed, double hold, double max_s,
               Watch* watch) {
  const double end = sim.time() + max_s;
  Nodes prev = sim.nodes(), now;
  double still_since = sim.time();
  while (sim.time() < end) {
    const double t0 = sim.time();
    advance(sim, obs, watch, now);
    const double dt = sim.time() - t0;
    double fastest = 0.0;
    for (int i = 0; i < Tensegrity::kNodes; ++i)
      fastest = std::max(fastest, (now[i] - prev[i]).norm() / dt);
    prev = now;
    if (fastest > speed) still_since = sim.time();
    if (sim.time() - still_since >= hold) return true;
  }
  return false;
}

}  // namespace

bool settle(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics, double max_s,
            Watch* watch) {
  return restBelow(sim, obs, physics.settle_speed_m_per_s, physics.settle_time_s, max_s, watch);
}

bool waitStill(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics, Watch* watch) {
  return restBelow(sim, obs, kStillSpeedFraction * physics.settle_speed_m_per_s,
                   physics.settle_time_s, kStillMaxS, watch);
}

RollResult executeRoll(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics,
                       const GaitRoll& roll, Watch* watch, RollOptions options) {
  const double start = sim.time();
  RestLengths target = sim.nominalRestLengths();
  for (std::size_t i = 0; i < roll.cables.size(); ++i)
    target[roll.cables[i]] += roll.rest_change_m[i];
  sim.commandRestLengths(target);
  RollResult r;
  Nodes nodes;
  while (sim.time() - start < roll.timeout_s) {
    const MeasuredPose m = advance(sim, obs, watch, nodes);
    if (m.face_known && m.face == roll.to) {
      r.landed = true;
      break;
    }
  }
  sim.commandRestLengths(sim.nominalRestLengths());
  // Restoring takes as long as contracting did; then the body comes to rest.
  double most = 0.0;
  for (double d : roll.rest_change_m) most = std::max(most, std::abs(d));
  const double restore_s = most / physics.motor_speed_m_per_s + sim.actuatorDelay();
  const double restored = sim.time() + restore_s;
  while (sim.time() < restored) advance(sim, obs, watch, nodes);
  r.settled = settle(sim, obs, physics, 4.0 * physics.settle_time_s + 2.0, watch);
  if (r.settled && options.wait_still) r.still = waitStill(sim, obs, physics, watch);
  r.end = obs.measure(sim.nodes(), sim.time());
  r.seconds = sim.time() - start;
  return r;
}

}  // namespace tensegrone::sim
