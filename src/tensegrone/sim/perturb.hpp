#pragma once
// Randomized physics for simulation campaigns (docs/sim.md, "Perturbations"): `--perturb SPEC`,
// SPEC a comma-separated list of `name=low:high` (or `name=value`). A bare name (friction,
// rod_mass, ...) is a factor on the nominal value; a name with its unit (rod_mass_kg,
// ground_tilt_deg, actuator_delay_s) is an absolute value. Each run draws from the ranges with its
// own seed, runSeed(S, k), which does not depend on the number of runs.
#include <cstdint>
#include <string>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/sim/simulator.hpp"

namespace tensegrone::sim {

/// The documented `--perturb default`.
inline constexpr const char* kDefaultPerturb =
    "friction=0.7:1.3,rod_mass=0.9:1.1,cable_stiffness=0.8:1.2,pretension=0.9:1.1,"
    "ground_tilt_deg=0:2,actuator_delay_s=0:0.05";

struct PerturbRange {
  std::string name;  ///< as the SPEC gives it
  double low = 1.0;
  double high = 1.0;
};

struct PerturbSpec {
  std::string text;  ///< the SPEC as given ("" for none; "default" stays "default")
  std::vector<PerturbRange> ranges;
};

/// Parses SPEC ("" = no perturbation, "default" = kDefaultPerturb). @throws InputError naming the
/// token that is not `name=low:high`, names an unknown parameter, repeats one, or gives a range
/// out of bounds (factors in (0, 10], absolute values in the scenario key's range).
PerturbSpec parsePerturb(const std::string& text);

/// The names a SPEC may use, with what each means (for --help and the docs' test).
std::vector<std::string> perturbNames();

/// The seed of run k (1-based) of a campaign with seed S: a SplitMix64 mix of both, below 2^53 so
/// that every JSON reader holds it exactly.
std::uint64_t runSeed(std::uint64_t seed, int run);

/// Run k's physical world: the nominal physics with every range drawn uniformly, each name from
/// its own stream of the run's seed (the draws do not depend on the SPEC's order).
RunSettings drawRun(const PhysicsSpec& nominal, const PerturbSpec& spec, std::uint64_t seed,
                    int run);

}  // namespace tensegrone::sim
