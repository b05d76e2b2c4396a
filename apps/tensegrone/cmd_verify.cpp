// tensegrone verify SCENARIO PLAN.json [--truth [--map-resolution R]]: the independent checker
// (exit 0 valid, 1 invalid, 2 unreadable); --truth checks a plan made in a map against the analytic
// scenario it was scanned from (docs/verify.md).
#include <iostream>

#include "command.hpp"
#include "scenario_loading.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/verify/plan_check.hpp"

namespace tensegrone::cli {
namespace {

struct VerifyArgs {
  std::string scenario, plan;
  bool truth = false;
  double map_resolution = 0.1;  // the scenario reader's default resolution_m
};

int runVerify(const VerifyArgs& a) {
  const std::string& plan_path = a.plan;
  if (a.truth && !(a.map_resolution > 0.0 && a.map_resolution <= 100.0)) {
    throw InputError("--map-resolution: must be in (0, 100] m");
  }
  const CheckedScenario checked = loadCheckedScenario(a.scenario);
  const Plan plan = io::readPlanFile(plan_path);
  std::vector<verify::Violation> violations;
  if (a.truth) {
    verify::VerifyOptions options;
    options.support_tol_m = verify::truthSupportTolerance(a.map_resolution);
    std::cout << plan_path << ": checked against the truth " << a.scenario
              << ": scenario and map digests not compared, surfaces matched by position, support "
                 "height tolerance "
              << options.support_tol_m << " m (half the map's resolution " << a.map_resolution
              << " m, and 5 mm)\n";
    violations = verify::verifyPlanInTruth(checked.scenario, checked.world, plan, options);
  } else {
    violations = verify::verifyPlan(checked.scenario, checked.world, plan);
  }
  for (const auto& v : violations) std::cout << plan_path << ": " << v.str() << '\n';
  if (!violations.empty()) {
    std::cout << plan_path << ": invalid (" << violations.size() << " violations)\n";
    return 1;
  }
  std::cout << plan_path << ": valid\n";
  return kExitOk;
}

const bool registered = registerCommand(
    {"verify", "Check a plan against its scenario with exact geometry (exit 0 valid, 1 invalid)",
     [](CLI::App& sub) {
       auto args = std::make_shared<VerifyArgs>();
       sub.add_option("scenario", args->scenario, "Scenario file")->required();
       sub.add_option("plan", args->plan, "Plan file")->required();
       auto* truth =
           sub.add_flag("--truth", args->truth,
                        "The plan was made in another scenario (a map): check it against this one, "
                        "the analytic truth (docs/verify.md)");
       sub.add_option(
              "--map-resolution", args->map_resolution,
              "With --truth: the map's cell side in m (support tolerance: half of it and 5 mm)")
           ->capture_default_str()
           ->needs(truth);
       return [args]() { return runVerify(*args); };
     }});

}  // namespace
}  // namespace tensegrone::cli
