#pragma once
// The gait search one roll at a time (findGait runs it over all 60 directed rolls).
#include <memory>
#include <optional>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/sim/perturb.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {

/// Perturbed world `sample` (from 0) of body.rolls()[roll] in a search with `seed`: run sample + 1
/// of a seed mixed from the search's seed and the roll, apart from the seeds calibrate and
/// simulate draw from (sim::runSeed).
RunSettings gaitSearchWorld(const PhysicsSpec& nominal, const PerturbSpec& perturb,
                            std::uint64_t seed, int roll, int sample);

/// gaitSearchWorld(..., sample) with the ground at the top of `perturb`'s ground_tilt_deg range
/// (GaitSearchSettings::steep_world); none when `perturb` does not tilt the ground.
std::optional<RunSettings> gaitSearchSteepWorld(const PhysicsSpec& nominal,
                                                const PerturbSpec& perturb, std::uint64_t seed,
                                                int roll, int sample);

/// The steep worlds (GaitSearchSettings::steep_world): the ground's fall line in four directions.
inline constexpr int kSteepWorlds = 4;

/// How many perturbed worlds the search judges a command in: perturbed_samples, and the steep
/// world with steep_world.
int gaitSearchWorlds(const GaitSearchSettings& settings);

class GaitSearch {
 public:
  GaitSearch(const Tensegrity& body, const PhysicsSpec& physics, std::uint64_t seed,
             const GaitSearchSettings& settings);
  ~GaitSearch();
  /// The command for body.rolls()[roll]: first the images, under the body's symmetries, of the
  /// verified commands in `known`, then candidates near the tipping edge in a seeded order. Each is
  /// run from rest on flat ground; the first that lands on the roll's face and settles there is
  /// returned verified. Unverified: the landing face's cable at 30 % contraction.
  GaitRoll search(int roll, const std::vector<GaitRoll>& known);
  /// Runs one command from rest on `cmd.from`; true when it ends settled on `cmd.to`.
  bool verify(const GaitRoll& cmd);
  /// In how many of body.rolls()[roll]'s perturbed worlds (GaitSearchSettings::perturbed_samples)
  /// `cmd` lands as verify() asks; it stops counting once it cannot exceed `to_beat`.
  int perturbedLandings(int roll, const GaitRoll& cmd, int to_beat = -1);
  /// perturbedLandings of the command the last search() returned (-1: none landed nominally).
  int lastPerturbedLandings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tensegrone::sim
