#pragma once
// What holds the scenario's shape (docs/sim.md, Rest shape): a force-density equilibrium of the six
// rods, the 24 cables and six members along the virtual edges (the octocopter's frame links).
#include "tensegrone/core/physics.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {

/// Member forces (N) and rest lengths (m) of the symmetric self-stress in the rigid shape.
struct RestShape {
  double cable_length = 0.0;         ///< c, every cable
  double cable_tension = 0.0;        ///< = physics.pretension_n
  double cable_rest_length = 0.0;    ///< c - T / k
  double virtual_length = 0.0;       ///< 2s
  double virtual_force = 0.0;        ///< > 0 tension, < 0 compression (a strut)
  double virtual_rest_length = 0.0;  ///< 2s - F / k
  double rod_compression = 0.0;      ///< force along each rod
  bool virtual_members = false;      ///< false at 2s = L/2, where cables alone carry the shape
};

/// Node equilibrium with force densities q (force / length) by the body's symmetry: at node 0 =
/// (s, 0, -h) the four cables, the virtual edge and the rod balance when q_v = q_c (h - 2s) / s and
/// q_r = q_c (2h - s) / h; q_v vanishes at s = h / 2 (2s / L = 0.5, the 48.19° shape).
RestShape restShape(const Tensegrity& body, const PhysicsSpec& physics);

}  // namespace tensegrone::sim
