#pragma once
// The executive's view of a body (docs/execute.md, The robot): measured node positions in, roll
// and flight commands out. SimRobot is the MuJoCo body behind it; a real robot can stand in.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/pose.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/trace.hpp"
#include "tensegrone/execute/faults.hpp"
#include "tensegrone/sim/simulator.hpp"

namespace tensegrone::execute {

using Nodes = std::array<Vec3, 12>;

class Robot {
 public:
  /// Called with every measurement (time, node positions) while a command runs.
  using Listener = std::function<void(double t, const Nodes& nodes)>;
  virtual ~Robot() = default;
  virtual Nodes nodes() const = 0;
  virtual double time() const = 0;
  /// Executes one cable command and returns with the body at rest (or after its timeout).
  virtual void roll(const GaitRoll& command) = 0;
  /// Flies the curve from wherever the body is, lands, and returns with the body at rest.
  virtual void fly(const FlySegment& flight) = 0;
  /// Lets the body settle (at most `max_s`).
  virtual void settle(double max_s) = 0;
  /// The surface the body rolls on from now on: touching its obstacle's top is expected.
  virtual void expectSupport(SurfaceId surface) = 0;
  /// Every unexpected contact felt so far, in time order (a real robot: its bump or cable-tension
  /// sensing): any obstacle but the expected support's, anything in flight.
  virtual const std::vector<ContactRecord>& contacts() const = 0;
  void setListener(Listener l) { listener_ = std::move(l); }

 protected:
  Listener listener_;
};

/// The simulated body in the (possibly perturbed) world of `settings`, with injected faults.
class SimRobot : public Robot {
 public:
  /// `world` is the simulated world (the scenario's plus obstacles the executive does not know).
  SimRobot(const Scenario& scenario, const WorldSpec& world, const sim::RunSettings& settings,
           std::vector<InjectedFault> faults);
  ~SimRobot() override;
  void place(const Pose& pose);
  Nodes nodes() const override;
  double time() const override;
  void roll(const GaitRoll& command) override;
  void fly(const FlySegment& flight) override;
  void settle(double max_s) override;
  void expectSupport(SurfaceId surface) override;
  const std::vector<ContactRecord>& contacts() const override;
  long steps() const;
  /// What the last flight measured: tracking error against its curve.
  double lastFlightMaxError() const;
  double lastFlightRmsError() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tensegrone::execute
