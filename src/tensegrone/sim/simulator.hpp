#pragma once
// Executes a plan on a MuJoCo model of the tensegrone (docs/sim.md): six rods, 24 cables, the
// octocopter, the world's obstacles. What it reports is what a robot would measure.
#include <atomic>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/trace.hpp"

namespace tensegrone::sim {

/// One run's physical world: the (possibly perturbed) parameters and the run's own seed.
struct RunSettings {
  PhysicsSpec physics;
  double ground_tilt_deg = 0.0;
  double actuator_delay_s = 0.0;
  std::uint64_t seed = 1;
  int run = 1;
  std::map<std::string, double> parameters;  ///< copied into the trace (the drawn values)
  long max_steps = 20'000'000;               ///< the trace's size cap is in steps
  int max_path_samples = 4000;               ///< measured poses kept for the viewer
  /// The caller's stop flag (a Ctrl-C in the Python binding): raised, the run throws StopRequested
  /// at its next measurement.
  const std::atomic<bool>* stop = nullptr;
};

/// A run left at RunSettings::stop's request: it has no trace.
class StopRequested : public std::runtime_error {
 public:
  StopRequested() : std::runtime_error("the simulation was stopped") {}
};

/// Throws StopRequested when `stop` is set and raised (called at every measurement).
inline void checkStop(const std::atomic<bool>* stop) {
  if (stop != nullptr && stop->load(std::memory_order_relaxed)) throw StopRequested();
}

/// Runs `plan` open loop. Throws InputError (with MuJoCo's message) for a model MuJoCo refuses,
/// StopRequested when settings.stop is raised.
RunTrace runPlan(const Scenario& scenario, const Plan& plan, const GaitTable& gait,
                 const RunSettings& settings);

struct GaitSearchSettings {
  int max_candidates_per_roll = 64;
  double max_roll_s = 6.0;
  /// A command that lands nominally is also run in this many perturbed worlds (`perturb`, drawn
  /// from the search's seed and the roll); the one landing in the most of them is kept, and the
  /// first landing in all of them ends the roll's search (docs/sim.md, Gait search). 0: nominal
  /// only.
  int perturbed_samples = 4;
  /// Four more worlds, drawn as the next one but with the ground at the top of `perturb`'s
  /// ground_tilt_deg range (when it names one) falling in four directions from the body: a plan
  /// rolls in every direction, and a command that tips only on the flatter grounds of the range is
  /// not taken for sure because 4 draws missed the steep ones.
  bool steep_world = true;
  std::string perturb = "default";  ///< a --perturb SPEC (docs/sim.md, Perturbations)
  /// The caller's stop flag: raised, the search throws StopRequested before its next candidate.
  const std::atomic<bool>* stop = nullptr;
};

/// The settings as the gait file's provenance states them ("max_candidates_per_roll=64 ...").
std::string describe(const GaitSearchSettings& settings);

/// Finds, on flat ground, a cable command for every directed roll (tensegrone gait).
GaitTable findGait(const Scenario& scenario, const PhysicsSpec& physics, std::uint64_t seed,
                   const GaitSearchSettings& settings = {});

}  // namespace tensegrone::sim
