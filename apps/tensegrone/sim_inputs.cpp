#include "sim_inputs.hpp"

#include <unistd.h>

#include <iostream>

#include "scenario_loading.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/io/physics_read.hpp"
#include "tensegrone/io/sha256.hpp"
#include "tensegrone/sim/campaign.hpp"
#include "tensegrone/sim/simulator.hpp"

namespace tensegrone::cli {

GaitTable searchGait(const Scenario& scenario, const PhysicsSpec& physics, std::uint64_t seed) {
  GaitTable g = sim::findGait(scenario, physics, seed);
  g.robot_sha256 = io::robotPhysicsSha256(scenario.robot, physics);
  g.seed = seed;
  return g;
}

SimInputs loadSimInputs(const std::string& scenario_path, const std::string& gait_path,
                        std::uint64_t seed, const std::string& command) {
  SimInputs in;
  in.scenario = loadCheckedScenario(scenario_path).scenario;
  in.physics = io::scenarioPhysics(in.scenario);
  const std::string robot = io::robotPhysicsSha256(in.scenario.robot, in.physics);
  if (!gait_path.empty()) {
    const std::string text = io::readFile(gait_path);
    in.gait = io::parseGaitJson(text, gait_path);
    sim::checkGait(in.gait, in.scenario, gait_path);
    if (in.gait.robot_sha256 != robot) {
      throw InputError({Fault{gait_path, 0, 0, "robot_sha256",
                              "the table was made for another robot or physics than " +
                                  scenario_path + "'s (tensegrone gait makes a new one)"}});
    }
    in.gait_sha256 = io::sha256Hex(text);
    return in;
  }
  std::cerr << command << ": no --gait given: searching the gait table first (seed " << seed
            << "; `tensegrone gait` saves one to reuse)\n";
  in.gait = searchGait(in.scenario, in.physics, seed);
  in.gait_sha256 = io::sha256Hex(io::writeGaitJson(in.gait));
  return in;
}

ProgressBar::ProgressBar(std::string what) : what_(std::move(what)), tty_(isatty(2) == 1) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::cerr << '\n';
}

void ProgressBar::operator()(int done, int total) {
  if (!tty_ || total <= 0) return;
  constexpr int kWidth = 30;
  const int filled = kWidth * done / total;
  std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << done << "/"
            << total << " " << what_ << std::flush;
  drawn_ = true;
}

}  // namespace tensegrone::cli
