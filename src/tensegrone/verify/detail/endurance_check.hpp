#pragma once
// The endurance rule (docs/verify.md, `roll.max_roll_s`): all rolls of a plan together last at
// most robot.energy.max_roll_s when the scenario sets it. Internal to verify.
#include <vector>

#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/verify/plan_check.hpp"

namespace tensegrone::verify::detail {

/// The plan's rolling time: each roll lasts its library outcome's duration_s (geometric: roll_s).
double rollingTime(const Scenario& sc, const Plan& plan);

/// One `roll.max_roll_s` violation when the rolls last longer than the limit; none without one.
std::vector<Violation> checkEndurance(const Scenario& sc, const Plan& plan);

}  // namespace tensegrone::verify::detail
