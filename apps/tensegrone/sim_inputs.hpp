#pragma once
// What simulate, gait and calibrate share: the scenario with its resolved physics, the gait table
// (read from --gait, or searched and said so), and a progress bar on a terminal.
#include <cstdint>
#include <string>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::cli {

struct SimInputs {
  Scenario scenario;
  PhysicsSpec physics;  ///< physicsDefaults(rod_length) with the file's robot.physics keys
  GaitTable gait;
  std::string gait_sha256;  ///< of the table's bytes (the file's, or the written search result)
};

/// Reads and checks the scenario; reads `gait_path` (its robot_sha256 must be this robot's) or,
/// when empty, searches the table with `seed` and says so on stderr (prefixed by `command`).
/// @throws InputError for bad input.
SimInputs loadSimInputs(const std::string& scenario_path, const std::string& gait_path,
                        std::uint64_t seed, const std::string& command);

/// sim::findGait with the table's provenance filled in.
GaitTable searchGait(const Scenario& scenario, const PhysicsSpec& physics, std::uint64_t seed);

/// "[#####.....] 5/10 runs" on stderr, redrawn in place; silent when stderr is not a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(std::string what);
  ~ProgressBar();
  void operator()(int done, int total);

 private:
  std::string what_;
  bool tty_ = false;
  bool drawn_ = false;
};

}  // namespace tensegrone::cli
