#pragma once
// The simulated tensegrone (docs/sim.md, Model): a MuJoCo model behind the interfaces a real robot
// offers: node positions out (what a motion-capture or a robot's own sensing gives), cable rest
// lengths and the octocopter's wrench in.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/pose.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {

inline constexpr int kCables = 24;
using RestLengths = std::array<double, kCables>;
using Nodes = std::array<Vec3, Tensegrity::kNodes>;

/// MuJoCo flagged the state (a bad acceleration, a full contact buffer): the run is unstable.
class Unstable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A rod geom touching an obstacle's geom.
struct RodContact {
  int rod = -1;
  int obstacle = -1;
  Vec3 where = Vec3::Zero();
};

class SimBody {
 public:
  /// @throws InputError with MuJoCo's message when MuJoCo refuses the model.
  SimBody(const WorldSpec& world, const Tensegrity& body, const PhysicsSpec& physics,
          double ground_tilt_deg = 0.0, double actuator_delay_s = 0.0);
  ~SimBody();
  SimBody(const SimBody&) = delete;
  SimBody& operator=(const SimBody&) = delete;

  /// Puts every rod where the rigid pose has it, raised by the rod radius (the end caps rest on the
  /// support), at rest, rest lengths nominal.
  void place(const Pose& pose);
  /// One time step (cables, octocopter, contacts). @throws Unstable.
  void step();

  /// The whole simulated state (MuJoCo's data, rest lengths, pending commands, faults), to run
  /// several commands from one settled state: restoring it continues bit for bit as it would have.
  struct State;
  std::shared_ptr<const State> save() const;
  void restore(const State& state);

  Nodes nodes() const;
  double time() const;
  long steps() const;
  double timeStep() const;
  double totalMass() const;
  /// m/s^2, world frame (tilted with the ground).
  Vec3 gravity() const;

  /// The rest lengths that hold the scenario's shape (docs/sim.md, Rest shape).
  const RestLengths& nominalRestLengths() const;
  /// Present rest lengths (they move toward the target at motor_speed_m_per_s).
  const RestLengths& restLengths() const;
  /// New targets; they take effect after the actuator delay.
  void commandRestLengths(const RestLengths& target);
  /// Seconds between a command and the motors starting to move.
  double actuatorDelay() const;
  /// Cable tensions of the last step (N, >= 0).
  std::array<double, kCables> tensions() const;

  /// The octocopter: its own pose (its flight controller's state estimate) and wrench (world
  /// frame).
  Vec3 dronePosition() const;
  Quat droneRotation() const;
  /// Its gyro: angular velocity, world frame.
  Vec3 droneAngularVelocity() const;
  void setDroneWrench(const Vec3& force, const Vec3& torque);
  /// Merged (flight): welded to both rods of its pair; separated (rolling): on one rod only.
  void setMerged(bool merged);

  /// Fault injection for the closed-loop executive's tests (docs/execute.md, Faults); the
  /// executive is never told. A broken cable carries no force from now on; a stuck cable's rest
  /// length stays where it is; a gust is a force (world frame, N) shared by the six rods.
  void breakCable(int cable);
  void jamCable(int cable);
  void setGust(const Vec3& force);

  /// Rod geoms touching an obstacle now (the ground is not an obstacle).
  std::vector<RodContact> obstacleContacts() const;
  /// The model's MJCF text (for docs and debugging).
  const std::string& xml() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tensegrone::sim
