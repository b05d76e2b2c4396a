#include "tensegrone/sim/flight.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tensegrone/sim/bspline.hpp"

namespace tensegrone::sim {
namespace {

// Closed-loop bandwidths (rad/s): position slow enough for a body hanging on cables, attitude
// faster; both critically damped.
constexpr double kPositionOmega = 3.0;
constexpr double kAttitudeOmega = 15.0;

Vec3 centre(const Nodes& n) {
  return std::accumulate(n.begin(), n.end(), Vec3(Vec3::Zero())) / static_cast<double>(n.size());
}

struct Controller {
  SimBody& sim;
  const PhysicsSpec& physics;
  Vec3 gravity;
  double mass;
  double inertia;  // about the centre: the node masses on their sphere
  Quat attitude;   // held: the octocopter's at takeoff
  Vec3 force = Vec3::Zero();

  // One control update from the measured centre and its velocity toward (p, v, a); thrust capped.
  void update(const Vec3& c, const Vec3& cv, const Vec3& p, const Vec3& v, const Vec3& a,
              double thrust_scale) {
    const double kp = kPositionOmega * kPositionOmega, kd = 2.0 * kPositionOmega;
    force = mass * (a + kp * (p - c) + kd * (v - cv) - gravity) * thrust_scale;
    if (force.norm() > physics.max_thrust_n) force *= physics.max_thrust_n / force.norm();
    hold();
  }

  // The attitude loop, every step from the octocopter's own gyro and attitude.
  void hold() {
    const Quat q = sim.droneRotation();
    Quat e = attitude * q.conjugate();  // rotation still to go, world frame
    if (e.w() < 0.0) e.coeffs() = -e.coeffs();
    const Vec3 axis_angle = 2.0 * e.vec();  // small-angle rotation vector
    const double kr = inertia * kAttitudeOmega * kAttitudeOmega,
                 kw = 2.0 * inertia * kAttitudeOmega;
    sim.setDroneWrench(force, kr * axis_angle - kw * sim.droneAngularVelocity());
  }
};

}  // namespace

FlightResult executeFlight(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics,
                           const FlySegment& fly, Watch* watch) {
  Nodes nodes = sim.nodes();
  Vec3 c = centre(nodes), cv = Vec3::Zero();
  // The body's inertia about its centre as if its mass sat at the nodes (a shell: 2/3 m r^2).
  double spread = 0.0;
  for (const Vec3& n : nodes) spread += (n - c).squaredNorm();
  const double mass = sim.totalMass();
  Controller ctl{sim,
                 physics,
                 sim.gravity(),
                 mass,
                 2.0 / 3.0 * mass * spread / nodes.size(),
                 sim.droneRotation()};
  sim.setMerged(true);
  FlightResult out;
  const double t0 = sim.time(), duration = flightDuration(fly);
  double sum2 = 0.0;
  long samples = 0;
  const auto measure = [&]() {
    const Vec3 prev = c;
    const double before = sim.time();
    for (int i = 0; i < kMeasureEvery; ++i) {
      if (i > 0) ctl.hold();
      sim.step();
    }
    nodes = sim.nodes();
    c = centre(nodes);
    cv = (c - prev) / (sim.time() - before);
    if (watch) watch->onMeasure(obs.measure(nodes, sim.time()), nodes);
  };
  // Track the curve; its end rests (v = a = 0) at the landing pose's centre.
  while (sim.time() - t0 < duration) {
    const double t = sim.time() - t0;
    ctl.update(c, cv, flightCurve(fly, t), flightCurve(fly, t, 1), flightCurve(fly, t, 2), 1.0);
    measure();
    const double err = (c - flightCurve(fly, sim.time() - t0)).norm();
    out.max_error_m = std::max(out.max_error_m, err);
    sum2 += err * err;
    ++samples;
  }
  out.rms_error_m = samples ? std::sqrt(sum2 / samples) : 0.0;
  // Landing: from the curve's end, sink slowly until three nodes touch, then fade the thrust out
  // with the attitude still held, separate and let the body settle.
  const Vec3 end = flightCurve(fly, duration);
  const double sink = 0.1;  // m/s
  const double sink_start = sim.time();
  while (sim.time() - sink_start < 3.0) {
    const Vec3 target = end - Vec3(0.0, 0.0, sink * (sim.time() - sink_start));
    ctl.update(c, cv, target, Vec3(0.0, 0.0, -sink), Vec3::Zero(), 1.0);
    measure();
    if (obs.measure(nodes, sim.time()).face_known) break;
  }
  const Vec3 touch = c;
  const double fade = 0.5, fade_start = sim.time();
  while (sim.time() - fade_start < fade) {
    const double s = 1.0 - (sim.time() - fade_start) / fade;
    ctl.update(c, cv, touch, Vec3::Zero(), Vec3::Zero(), s);
    measure();
  }
  sim.setDroneWrench(Vec3::Zero(), Vec3::Zero());
  sim.setMerged(false);
  out.settled = settle(sim, obs, physics, 4.0 * physics.settle_time_s + 2.0, watch);
  if (out.settled) waitStill(sim, obs, physics, watch);  // the next roll starts still
  out.landed = obs.measure(sim.nodes(), sim.time());
  return out;
}

}  // namespace tensegrone::sim
