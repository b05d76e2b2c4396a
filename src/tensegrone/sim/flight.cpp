#include "tensegrone/sim/flight.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tensegrone/sim/bspline.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/world/world.hpp"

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
                           const FlySegment& fly, Watch* watch, const LandingTarget* landing) {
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
  // The yaw to turn by: the planned landing yaw against the landing face's as measured now, less
  // the turn the landing itself gives; reached smoothly by the curve's end.
  const Quat attitude0 = ctl.attitude;
  double turn = 0.0;
  Vec3 shift = Vec3::Zero();
  if (landing) {
    turn =
        std::remainder(
            landing->yaw_deg - faceYawDeg(landing->face, nodes) - landing->drift.turn_deg, 360.0) *
        M_PI / 180.0;
    const double y = landing->yaw_deg * M_PI / 180.0;
    const Vec2 d = landing->drift.shift_m;
    shift = Vec3(std::cos(y) * d.x() - std::sin(y) * d.y(),
                 std::sin(y) * d.x() + std::cos(y) * d.y(), 0.0);
  }
  const auto ramp = [&](double t) {
    const double u = duration > 0.0 ? std::clamp(t / duration, 0.0, 1.0) : 1.0;
    return u * u * (3.0 - 2.0 * u);
  };
  // The curve moved against the landing's shift, smoothly (its derivatives left as they are: the
  // move is a few cm over the whole flight).
  const auto curve = [&](double t) -> Vec3 { return flightCurve(fly, t) - ramp(t) * shift; };
  const auto steer = [&](double t) {
    if (turn != 0.0)
      ctl.attitude = Quat(Eigen::AngleAxisd(turn * ramp(t), Vec3::UnitZ())) * attitude0;
  };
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
    steer(t);
    ctl.update(c, cv, curve(t), flightCurve(fly, t, 1), flightCurve(fly, t, 2), 1.0);
    measure();
    const double err = (c - curve(sim.time() - t0)).norm();
    out.max_error_m = std::max(out.max_error_m, err);
    sum2 += err * err;
    ++samples;
  }
  out.rms_error_m = samples ? std::sqrt(sum2 / samples) : 0.0;
  // Landing: from the curve's end, sink slowly until three nodes touch, then fade the thrust out
  // with the attitude still held, separate and let the body settle.
  steer(duration);
  const Vec3 end = curve(duration);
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

LandingDrift landingDrift(const Tensegrity& body, const PhysicsSpec& physics,
                          const FaceNodes& face) {
  WorldSpec flat;
  flat.bounds = Aabb{Vec3(-5, -5, 0), Vec3(5, 5, 5)};
  const world::World world(flat);
  SimBody sim(flat, body, physics);
  const BodyObserver obs(body, world, physics.rod_radius_m, kFaceEpsilon * body.rodLength());
  sim.place(body.restingPose(kGround, 0.0, face, Vec2::Zero(), 0.0));
  settle(sim, obs, physics, 3.0);
  waitStill(sim, obs, physics);
  const MeasuredPose before = obs.measure(sim.nodes(), sim.time());
  LandingDrift out;
  if (!before.face_known || before.face != face) return out;
  const Vec3 a = before.center, up(0.0, 0.0, 0.75 * body.rodLength());
  FlySegment hop;
  hop.knot_interval_s = 0.5;
  hop.control_points = {a, a, a, a + up, a + up, a + up, a, a, a};
  const FlightResult f = executeFlight(sim, obs, physics, hop);
  if (!f.landed.face_known || f.landed.face != face) return out;
  out.turn_deg = std::remainder(f.landed.yaw_deg - before.yaw_deg, 360.0);
  const double y = before.yaw_deg * M_PI / 180.0;
  const Vec2 d = (f.landed.center - before.center).head<2>();
  out.shift_m =
      Vec2(std::cos(y) * d.x() + std::sin(y) * d.y(), -std::sin(y) * d.x() + std::cos(y) * d.y());
  return out;
}

}  // namespace tensegrone::sim
