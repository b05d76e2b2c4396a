#pragma once
// Rolls made by cables (docs/sim.md, Rolling): contract a gait roll's cables, watch the contact
// face, stop when the planned face is down or at the timeout, restore, wait until settled.
#include <string>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/trace.hpp"
#include "tensegrone/sim/body.hpp"
#include "tensegrone/sim/observer.hpp"

namespace tensegrone::sim {

/// Watches a run: called with every measured pose (every kMeasureEvery steps).
struct Watch {
  virtual ~Watch() = default;
  virtual void onMeasure(const MeasuredPose& pose, const Nodes& nodes) = 0;
};

/// Steps between two measurements (the executive's sensing rate: 100 Hz at the 2 ms default).
inline constexpr int kMeasureEvery = 5;

/// Steps until every node has been slower than settle_speed for settle_time, or max_s passed.
/// Returns true when settled. @throws Unstable.
bool settle(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics, double max_s,
            Watch* watch = nullptr);

struct RollResult {
  bool landed = false;  ///< `to` was down while contracted
  bool settled = false;
  MeasuredPose end;  ///< after restoring and settling
  double seconds = 0.0;
};

/// Executes one roll command from wherever the body is. @throws Unstable.
RollResult executeRoll(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics,
                       const GaitRoll& roll, Watch* watch = nullptr);

}  // namespace tensegrone::sim
