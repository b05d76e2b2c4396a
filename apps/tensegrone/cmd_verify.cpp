// tensegrone verify SCENARIO PLAN.json: the independent checker (exit 0 valid, 1 invalid, 2
// unreadable).
#include <iostream>

#include "command.hpp"
#include "scenario_loading.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/verify/plan_check.hpp"

namespace tensegrone::cli {
namespace {

int runVerify(const std::string& scenario_path, const std::string& plan_path) {
  const CheckedScenario checked = loadCheckedScenario(scenario_path);
  const Plan plan = io::readPlanFile(plan_path);
  const auto violations = verify::verifyPlan(checked.scenario, checked.world, plan);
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
       auto paths = std::make_shared<std::pair<std::string, std::string>>();
       sub.add_option("scenario", paths->first, "Scenario file")->required();
       sub.add_option("plan", paths->second, "Plan file")->required();
       return [paths]() { return runVerify(paths->first, paths->second); };
     }});

}  // namespace
}  // namespace tensegrone::cli
