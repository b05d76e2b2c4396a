#include "tensegrone/sim/rest_shape.hpp"

#include <cmath>

namespace tensegrone::sim {

RestShape restShape(const Tensegrity& body, const PhysicsSpec& physics) {
  const double h = 0.5 * body.rodLength();
  const double s = body.rodOffset();
  RestShape r;
  r.cable_length = body.cableLength();
  r.cable_tension = physics.pretension_n;
  const double qc = r.cable_tension / r.cable_length;
  const double qv = qc * (h - 2.0 * s) / s;
  const double qr = qc * (2.0 * h - s) / h;
  r.virtual_length = 2.0 * s;
  r.virtual_force = qv * r.virtual_length;
  r.rod_compression = qr * body.rodLength();
  const double k = physics.cable_stiffness_n_per_m;
  r.cable_rest_length = r.cable_length - r.cable_tension / k;
  r.virtual_rest_length = r.virtual_length - r.virtual_force / k;
  // Below a thousandth of the cable tension the members would carry nothing measurable.
  r.virtual_members = std::abs(r.virtual_force) > 1e-3 * r.cable_tension;
  return r;
}

}  // namespace tensegrone::sim
