// SimRobot: the MuJoCo body behind the executive's Robot interface, with the injected faults
// applied where the world would apply them (docs/execute.md, Faults).
#include "tensegrone/execute/robot.hpp"

#include "tensegrone/sim/body.hpp"
#include "tensegrone/sim/contact_watch.hpp"
#include "tensegrone/sim/flight.hpp"
#include "tensegrone/sim/observer.hpp"
#include "tensegrone/sim/roll.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::execute {

struct SimRobot::Impl : sim::Watch {
  Tensegrity body;
  world::World world;
  PhysicsSpec physics;
  sim::SimBody sim;
  sim::BodyObserver obs;
  sim::ContactWatch watch;
  std::vector<ContactRecord> contacts;
  std::vector<InjectedFault> faults;
  std::vector<bool> applied;
  std::vector<bool> ended;  // gusts that blew out
  Robot::Listener* listener = nullptr;
  const std::atomic<bool>* stop;  // the caller's stop flag (sim::RunSettings::stop)
  int rolls = 0;
  sim::FlightResult last_flight;

  Impl(const Scenario& sc, const WorldSpec& w, const sim::RunSettings& rs,
       std::vector<InjectedFault> f)
      : body(sc.robot.tensegrity),
        world(w),
        physics(rs.physics),
        sim(w, body, rs.physics, rs.ground_tilt_deg, rs.actuator_delay_s),
        obs(body, world, rs.physics.rod_radius_m, sim::kFaceEpsilon * body.rodLength()),
        watch(sim, world, body),
        faults(std::move(f)),
        applied(faults.size(), false),
        ended(faults.size(), false),
        stop(rs.stop) {}

  void apply(const InjectedFault& f) {
    switch (f.kind) {
      case FaultKind::kCableBreak:
        sim.breakCable(f.cable);
        break;
      case FaultKind::kCableStuck:
        sim.jamCable(f.cable);
        break;
      case FaultKind::kGust:
        sim.setGust(f.force);
        break;
      case FaultKind::kRollFail:
        break;  // handled where the roll is commanded
    }
  }

  // Timed faults, checked at every measurement.
  void onMeasure(const MeasuredPose& pose, const sim::Nodes& nodes) override {
    sim::checkStop(stop);
    for (std::size_t i = 0; i < faults.size(); ++i) {
      const InjectedFault& f = faults[i];
      if (f.at_t < 0.0) continue;
      if (!applied[i] && pose.t >= f.at_t) {
        applied[i] = true;
        apply(f);
      }
      if (f.kind == FaultKind::kGust && applied[i] && !ended[i] &&
          pose.t >= f.at_t + f.duration_s) {
        ended[i] = true;
        sim.setGust(Vec3::Zero());
      }
    }
    watch.check(pose, nodes, contacts);
    if (listener && *listener) (*listener)(pose.t, nodes);
  }
};

SimRobot::SimRobot(const Scenario& scenario, const WorldSpec& world,
                   const sim::RunSettings& settings, std::vector<InjectedFault> faults)
    : impl_(std::make_unique<Impl>(scenario, world, settings, std::move(faults))) {
  impl_->listener = &listener_;
}

SimRobot::~SimRobot() = default;

void SimRobot::place(const Pose& pose) { impl_->sim.place(pose); }
Nodes SimRobot::nodes() const { return impl_->sim.nodes(); }
double SimRobot::time() const { return impl_->sim.time(); }
long SimRobot::steps() const { return impl_->sim.steps(); }
double SimRobot::lastFlightMaxError() const { return impl_->last_flight.max_error_m; }
double SimRobot::lastFlightRmsError() const { return impl_->last_flight.rms_error_m; }

void SimRobot::roll(const GaitRoll& command) {
  Impl& s = *impl_;
  ++s.rolls;
  bool fails = false;
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const InjectedFault& f = s.faults[i];
    if (f.at_roll != s.rolls || s.applied[i]) continue;
    s.applied[i] = true;
    if (f.kind == FaultKind::kRollFail)
      fails = true;
    else
      s.apply(f);
  }
  if (fails) {  // the motors do not answer: the command is lost, the body stays
    settle(1.0);
    return;
  }
  sim::executeRoll(s.sim, s.obs, s.physics, command, &s);
}

void SimRobot::fly(const FlySegment& flight) {
  impl_->watch.flying = true;
  impl_->last_flight =
      sim::executeFlight(impl_->sim, impl_->obs, impl_->physics, flight, impl_.get());
  impl_->watch.flying = false;
}

void SimRobot::expectSupport(SurfaceId surface) { impl_->watch.surface = surface; }
const std::vector<ContactRecord>& SimRobot::contacts() const { return impl_->contacts; }

void SimRobot::settle(double max_s) {
  sim::settle(impl_->sim, impl_->obs, impl_->physics, max_s, impl_.get());
}

}  // namespace tensegrone::execute
