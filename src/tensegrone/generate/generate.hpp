#pragma once
// The scenario suites of docs/suites.md (tensegrone generate FAMILY --seed N): forest, city,
// wall, plateau, maze, scale-N and site. Deterministic (one seeded Rng), valid (checked with
// verify's scenario rules before they are returned) and solvable by construction: each carries a
// witness, a clear rolling corridor on a rollable surface or a clear flight, kept free of obstacles
// while they are placed.
#include <cstdint>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::generate {

/// A way from start to goal that the generator kept clear: legs of a polyline, each rolled or
/// flown. A rolling leg keeps `roll_half_width` between its centre line (at the body centre's
/// height) and every obstacle; a flight keeps the body's bounding radius plus the aerial clearance
/// plus `flight_margin`.
struct Witness {
  struct Leg {
    bool fly = false;
    SurfaceId on = kGround;    ///< the surface a rolling leg stays on
    std::vector<Vec3> points;  ///< body-centre positions
  };
  std::vector<Leg> legs;
  double roll_half_width = 0.0;
  double flight_margin = 0.0;
  std::string describe() const;
};

struct Generated {
  Scenario scenario;
  Witness witness;
};

/// "forest", "city", "wall", "plateau", "maze", "scale-10", "scale-100", "scale-1000",
/// "scale-10000" and "site" (the kilometre worlds).
const std::vector<std::string>& familyNames();

/// Generates one scenario of `family` from `seed` (the same seed gives the same scenario).
/// @throws InputError for an unknown family.
Generated generateScenario(const std::string& family, std::uint64_t seed);

}  // namespace tensegrone::generate
