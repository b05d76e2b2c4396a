#pragma once
// The roadmap query of a scenario.
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/roadmap/roadmap.hpp"

namespace tensegrone::roadmap {

/// Figures of the robot's body that the roadmap needs (the tensegrity model gives them).
struct BodyFigures {
  double body_radius = 0.0;          ///< bounding sphere
  double footprint_radius = 0.0;     ///< largest distance from a face's circumcentre to its nodes
  double start_centre_height = 0.0;  ///< centre height resting on the start face
  double goal_centre_height = 0.0;   ///< on the goal face (the start face's when any face will do)
};

/// Start and goal as body-centre positions (surface height + centre height; a hover goal as given),
/// modes, clearances and energy from the scenario. @pre the scenario is valid for `world`.
RoadmapQuery queryOf(const Scenario& scenario, const world::World& world, const BodyFigures& body);

}  // namespace tensegrone::roadmap
