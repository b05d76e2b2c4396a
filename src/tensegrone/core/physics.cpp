// Physical defaults scaled from NASA's SUPERball (docs/sim.md, Parameters): a published six-bar
// robot with 1.7 m rods. Geometric similarity under gravity (Froude scaling, factor l = L / 1.7):
// masses and forces go as l^3, stiffness as l^2, so every natural period and the gravity's time
// scale both go as l^0.5 and a scaled robot moves like SUPERball in slow motion.
#include <cmath>

#include "tensegrone/core/physics.hpp"

namespace tensegrone {

PhysicsSpec physicsDefaults(double rod_length_m) {
  const double l = rod_length_m / 1.7;
  const double l3 = l * l * l;
  PhysicsSpec p;
  p.rod_mass_kg = 1.0 * l3;  // the tube, 1.0 kg of a 3.4 kg strut
  p.end_mass_kg = 1.2 * l3;  // an end cap with its motor and electronics
  p.rod_radius_m = 0.025 * l;
  // Not SUPERball's: the octocopter, a ninth of the robot's mass. It rides on one rod while
  // rolling, and twice this mass tipped the 45° body off its open faces (docs/sim.md, Parameters).
  p.drone_mass_kg = 3.0 * l3;
  // A flat frame of radius L/4: (m r^2 / 4, m r^2 / 4, m r^2 / 2) about its thrust axis (body z).
  const double r = 0.25 * rod_length_m;
  p.drone_inertia_kgm2 = Vec3(0.25, 0.25, 0.5) * p.drone_mass_kg * r * r;
  p.cable_stiffness_n_per_m = 3000.0 * l * l;  // the top of SUPERball's range: less sag
  p.pretension_n = 100.0 * l3;
  // Critical damping of a node's share of mass (its end mass and half its tube) on one cable.
  p.cable_damping_ns_per_m =
      2.0 * std::sqrt(p.cable_stiffness_n_per_m * (p.end_mass_kg + 0.5 * p.rod_mass_kg));
  p.motor_speed_m_per_s = 0.1 * std::sqrt(l);
  p.friction = 1.0;
  p.time_step_s = 0.002;
  p.settle_speed_m_per_s = 0.01 * std::sqrt(l);
  p.settle_time_s = 0.3 * std::sqrt(l);
  // Twice the robot's weight: 6 rods with two end masses each, and the octocopter.
  p.max_thrust_n = 2.0 * 9.81 * (6.0 * (p.rod_mass_kg + 2.0 * p.end_mass_kg) + p.drone_mass_kg);
  return p;
}

}  // namespace tensegrone
