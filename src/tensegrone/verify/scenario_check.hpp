#pragma once
// The meaning of a scenario (docs/scenario.md, Faults): one place for its rules, callable from
// code; io checks syntax and types.
#include <vector>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone {
class Tensegrity;
}
namespace tensegrone::world {
class World;
}

namespace tensegrone::verify {

/// The meaning of a scenario, the one place for its rules (io checks syntax and types). First the
/// rules between fields and sections: each `on` names an obstacle with a rollable top, the start
/// and goal lie in the bounds, `on: air` needs fly, a flying robot has takeoff faces or a thrust
/// axis but not both (when one fails, only these are reported). Then each named
/// face is a face of the hull, each prism a simple polygon with area, no obstacle wholly outside
/// the bounds (when one of these fails, only these are reported); then the start's resting body
/// (its face on its surface at start.position, turned by yaw_deg) collides with an obstacle,
/// leaves the bounds, or is not supported (a contact node off its surface); the goal position lies
/// on no part of its surface (or inside an obstacle; a hover goal: inside an obstacle); a
/// thrust-axis rule that makes no face a takeoff face while the robot can fly; a flying-only robot
/// whose start face is not a takeoff face. Each fault carries FILE:LINE:COLUMN from
/// scenario.source. A calibrated primitive library's faults against the body
/// (PrimitiveLibrary::fromData, docs/primitives.md) follow, at the library file's lines.
/// @pre scenario passed io's checks and world was built from scenario.world.
std::vector<Fault> checkScenario(const Scenario& scenario, const world::World& world,
                                 const Tensegrity& tensegrity);

/// Replaces each `on: map` (kMapTopUnder) of the start and the goal by the map's rollable top under
/// its position, the highest when several are (docs/scenario.md); a fault at start.on / goal.on
/// for one with no top found under it. The planner needs the surfaces resolved: callers that load
/// a scenario call this once the World is built, before planning.
std::vector<Fault> resolveMapTops(Scenario& scenario, const world::World& world);

/// The same with the Tensegrity built from scenario.robot.tensegrity.
std::vector<Fault> checkScenario(const Scenario& scenario, const world::World& world);

/// The same with the World built here too (only once the shapes are sound): for a Scenario built
/// in code as for one read from a file.
std::vector<Fault> checkScenario(const Scenario& scenario);

/// Only the rules a World needs before it can be built (those between fields and sections, hull
/// faces, prism outlines, obstacles in the bounds): a caller that builds the World itself checks
/// these first.
std::vector<Fault> checkShapes(const Scenario& scenario);

/// @throws InputError with every fault of checkScenario(scenario), when there is one.
void requireValidScenario(const Scenario& scenario);

/// True when the body at `pose` (its hull, sampled on every face at spacing <= rod_length / 16)
/// keeps `clearance` from every obstacle except those of `ignore` (the surface it rests on).
bool bodyClear(const Tensegrity& tensegrity, const world::World& world,
               const std::array<Vec3, 12>& nodes, double clearance, SurfaceId ignore);

}  // namespace tensegrone::verify
