#pragma once
// A simulation campaign (tensegrone simulate): N open-loop runs of one plan, each in its own
// perturbed world, and their summary (docs/trace.md).
#include <functional>
#include <string>
#include <vector>

#include "tensegrone/core/trace.hpp"
#include "tensegrone/sim/perturb.hpp"
#include "tensegrone/sim/simulator.hpp"

namespace tensegrone::sim {

/// What executes one run: sim::runPlan in the CLI (tests pass a stand-in).
using RunPlanFn =
    std::function<RunTrace(const Scenario&, const Plan&, const GaitTable&, const RunSettings&)>;

struct CampaignSettings {
  int runs = 1;
  std::uint64_t seed = 1;
  PerturbSpec perturb;
  int only_run = 0;  ///< > 0: execute run k alone (the same record as in a campaign of any size)
  long max_steps_per_run = 20'000'000;
  std::string plan_sha256, gait_sha256;  ///< of the input files' bytes, copied into the trace
  std::function<void(int done, int total)> progress;  ///< after every run (may be empty)
};

/// Runs the campaign. @throws InputError for bad settings (runs < 1, only_run < 0) and whatever
/// `run` throws.
Trace runCampaign(const Scenario& scenario, const Plan& plan, const GaitTable& gait,
                  const PhysicsSpec& nominal, const CampaignSettings& settings,
                  const RunPlanFn& run);

/// The table's meaning for this robot: every roll's faces are faces of the hull and adjacent.
/// @throws InputError naming `file` and rolls[i] of each fault.
void checkGait(const GaitTable& gait, const Scenario& scenario, const std::string& file);

/// Median and 95th percentile, linearly interpolated between order statistics (0 for none).
Quantiles quantiles(std::vector<double> values);

/// The trace's summary (docs/trace.md defines every figure).
TraceSummary summarize(const std::vector<RunTrace>& runs);

}  // namespace tensegrone::sim
