#pragma once
// The gait search one roll at a time (findGait runs it over all 60 directed rolls).
#include <memory>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {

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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tensegrone::sim
