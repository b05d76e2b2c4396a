// tensegrone calibrate SCENARIO -o LIBRARY.json: every roll of the gait table sampled in
// simulation on flat ground, the mean outcomes and their spread as a primitive library
// (tensegrone-primitives/2, which plan and verify read, or /1 with --format 1; docs/sim.md).
#include <iostream>

#include "command.hpp"
#include "scenario_loading.hpp"
#include "sim_inputs.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/execute/faults.hpp"
#include "tensegrone/io/calibration_json.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/sim/calibrate.hpp"

namespace tensegrone::cli {
namespace {

struct CalibrateArgs {
  std::string scenario, output, perturb, gait, faults;
  int samples = 5;
  int format = 2;
  std::uint64_t seed = 1;
};

int runCalibrate(const CalibrateArgs& args) {
  refuseToOverwriteInputs({args.output}, {args.scenario, args.gait});
  sim::CalibrationSettings cs;
  cs.perturb = sim::parsePerturb(args.perturb);
  cs.samples = args.samples;
  cs.seed = args.seed;
  std::string fault_text;
  for (const execute::InjectedFault& f : execute::parseBodyFaults(args.faults)) {
    (f.kind == execute::FaultKind::kCableBreak ? cs.faults.broken : cs.faults.stuck)
        .push_back(f.cable);
    fault_text += (fault_text.empty() ? "" : ",") + execute::toString(f);
  }
  if (!cs.faults.empty() && args.format != 2) {
    throw InputError({Fault{"--format", 0, 0, "format",
                            "--faults needs --format 2 (the lost rolls are a /2 key)"}});
  }
  const SimInputs in = loadSimInputs(args.scenario, args.gait, args.seed, "calibrate");
  ProgressBar bar("roll samples");
  cs.progress = [&bar](int done, int total) { bar(done, total); };
  io::Calibration c;
  c.rolls = sim::calibrate(in.scenario, in.gait, in.physics, cs, sim::sampleRoll);
  c.scenario_sha256 = in.scenario.sha256;
  c.robot_sha256 = io::robotPhysicsSha256(in.scenario.robot, in.physics);
  c.gait_sha256 = in.gait_sha256;
  c.perturb = cs.perturb.text;
  c.seed = args.seed;
  c.samples = args.samples;
  c.faults = fault_text;
  if (!cs.faults.empty()) {
    for (const io::CalibratedRoll& r : c.rolls)
      if (!sim::keptWithFaults(r)) c.lost.emplace_back(r.from, r.to);
  }
  io::writeFileAtomically(args.output, io::writeCalibrationJson(c, args.format));
  int landed = 0;
  for (const io::CalibratedRoll& r : c.rolls) landed += r.landed > 0;
  std::cout << args.output << ": " << landed << " of " << c.rolls.size()
            << " rolls calibrated from " << args.samples << " samples each";
  if (!cs.faults.empty()) {
    std::cout << " with " << fault_text << "; " << c.lost.size()
              << " lost (not landed in every sample)";
  } else if (landed < static_cast<int>(c.rolls.size())) {
    std::cout << " (the others keep the geometric outcome)";
  }
  std::cout << '\n';
  return kExitOk;
}

const bool registered = registerCommand(
    {"calibrate", "Sample every roll in simulation and write a primitive library from the outcomes",
     [](CLI::App& sub) {
       auto args = std::make_shared<CalibrateArgs>();
       sub.add_option("scenario", args->scenario, "Scenario file (its robot and robot.physics)")
           ->required();
       sub.add_option("-o,--output", args->output, "Library file to write (tensegrone-primitives)")
           ->required();
       sub.add_option("--samples", args->samples, "Samples per roll (default 5)")
           ->check(CLI::Range(1, 10000));
       sub.add_option("--seed", args->seed, "Seed of the samples' draws (default 1)");
       sub.add_option("--perturb", args->perturb,
                      "name=low:high,... or default (docs/sim.md lists the names)");
       sub.add_option("--gait", args->gait, "Gait table (tensegrone-gait/1); else searched first");
       sub.add_option("--faults", args->faults,
                      "cable_break:C,cable_stuck:C,... : calibrate the damaged body (no @roll/@t: "
                      "from the start); rolls not landed in every sample are written as lost");
       sub.add_option("--format", args->format,
                      "2 (default: means, spread, provenance) or 1 (means only)")
           ->check(CLI::IsMember({1, 2}));
       return [args]() { return runCalibrate(*args); };
     }});

}  // namespace
}  // namespace tensegrone::cli
