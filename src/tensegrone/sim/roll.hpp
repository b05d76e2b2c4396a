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

/// "Still" (docs/sim.md, Rolling): every node slower than this fraction of settle_speed for
/// settle_time. MuJoCo's soft friction lets a body at rest creep while its contacts carry a
/// tangential load, for seconds after a roll; the next roll's outcome depends on how far it got.
inline constexpr double kStillSpeedFraction = 1.0 / 100.0;
/// The longest wait for "still" after "at rest" (a tilted ground may keep the body creeping).
inline constexpr double kStillMaxS = 6.0;

/// After settle(): steps until every node has been slower than kStillSpeedFraction settle_speed
/// for settle_time, or kStillMaxS passed. Returns true when still. @throws Unstable.
bool waitStill(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics,
               Watch* watch = nullptr);

struct RollResult {
  bool landed = false;  ///< `to` was down while contracted
  bool settled = false;
  bool still = false;  ///< the creep died out before the end (only with RollOptions::wait_still)
  MeasuredPose end;    ///< after restoring and settling
  double seconds = 0.0;
};

struct RollOptions {
  /// After at rest, wait until still (waitStill), so the next roll starts from the state the
  /// calibration measured; the gait search, which only asks where a roll lands, skips it.
  bool wait_still = true;
};

/// Executes one roll command from wherever the body is. @throws Unstable.
RollResult executeRoll(SimBody& sim, const BodyObserver& obs, const PhysicsSpec& physics,
                       const GaitRoll& roll, Watch* watch = nullptr, RollOptions options = {});

}  // namespace tensegrone::sim
