#pragma once
// The scenario's `robot.physics` block (docs/scenario.md): the simulator's parameters, one key per
// PhysicsSpec field with its unit in the name. Planning never reads it, so the scenario's hash
// leaves it out (scenarioSha256): a plan stays verifiable after a physics edit.
#include <string>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::io {

struct PhysicsKey {
  const char* name;
  int count;      ///< values: 1, or 3 for a vector
  double lo, hi;  ///< the accepted range
  bool lo_open;   ///< lo itself refused (a positive quantity)
  double* (*at)(PhysicsSpec& p, int i);
};

/// Every key of the block, in the documented order.
const std::vector<PhysicsKey>& physicsKeys();

/// `base` (physicsDefaults(rod_length)) with the keys the file gives.
PhysicsSpec applyPhysics(PhysicsSpec base, const PhysicsKeys& given);

/// The scenario's physics: physicsDefaults(rod_length) with the file's keys.
PhysicsSpec scenarioPhysics(const Scenario& scenario);

/// The block as YAML lines indented by `indent` ("" when nothing is given).
std::string writePhysicsBlock(const PhysicsKeys& given, const std::string& indent);

}  // namespace tensegrone::io
