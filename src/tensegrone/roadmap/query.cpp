#include "tensegrone/roadmap/query.hpp"

#include "tensegrone/world/world.hpp"

namespace tensegrone::roadmap {
RoadmapQuery queryOf(const Scenario& s, const world::World& world, const BodyFigures& body) {
  RoadmapQuery q;
  q.start = Vec3(s.start.position.x(), s.start.position.y(),
                 world.surfaceHeight(s.start.on) + body.start_centre_height);
  q.start_surface = s.start.on;
  q.goal = s.goal.position;
  q.goal_surface = s.goal.on;
  if (s.goal.on != kAir) q.goal.z() = world.surfaceHeight(s.goal.on) + body.goal_centre_height;
  q.can_roll = s.robot.can_roll;
  q.can_fly = s.robot.can_fly;
  q.body_radius = body.body_radius;
  q.footprint_radius = body.footprint_radius;
  q.centre_height = body.start_centre_height;
  q.rolling_clearance = s.robot.tensegrity.clearance;
  q.aerial_clearance = s.robot.aerial.clearance;
  q.energy = s.robot.energy;
  return q;
}

}  // namespace tensegrone::roadmap
