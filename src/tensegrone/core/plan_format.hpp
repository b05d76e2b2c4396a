#pragma once
// Figures of the plan format (docs/plan.md, docs/verify.md) that the planner meets and the verifier
// checks: named once here so the two cannot drift apart.

namespace tensegrone::plan_format {

/// A flight's samples run from t = 0 to its end at most this far apart (seconds).
inline constexpr double kFlightSampleStepS = 0.05;
/// Below the support height + bounding radius + clearance, the climb and the descent keep the
/// centre within this horizontal distance of the resting centre (metres).
inline constexpr double kClimbCorridorM = 0.01;
/// Per axis, |v| and |a| may exceed the aerial limits by this factor at most (the slack of a dense
/// evaluation against the control-point bound the planner meets).
inline constexpr double kLimitSlack = 1.02;

}  // namespace tensegrone::plan_format
