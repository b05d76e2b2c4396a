// A downstream program built against the installed tensegrone package: reads a scenario, checks it,
// plans it, verifies the plan and writes it atomically, as `tensegrone plan` does (the script
// compares the two files). Usage: consumer SCENARIO PLAN_OUT
#include <cstdio>
#include <exception>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

int main(int argc, char** argv) {
  namespace tg = tensegrone;
  if (argc != 3) {
    std::fputs("usage: consumer SCENARIO PLAN_OUT\n", stderr);
    return 2;
  }
  try {
    const tg::Scenario sc = tg::io::readScenarioFile(argv[1]);
    const tg::world::World world(sc.world);
    if (!tg::verify::checkScenario(sc, world).empty()) {
      std::fputs("consumer: the scenario breaks verify's rules\n", stderr);
      return 2;
    }
    const tg::planner::JointPlanner planner(sc);
    const tg::planner::PlanOutcome out =
        planner.plan(tg::Termination::afterSeconds(sc.planner.time_limit_s));
    if (!out.solved()) {
      std::fprintf(stderr, "consumer: no plan: %s\n", out.reason.c_str());
      return 3;
    }
    const auto violations = tg::verify::verifyPlan(sc, planner.world(), out.plan);
    if (!violations.empty()) {
      std::fprintf(stderr, "consumer: %zu violations\n", violations.size());
      return 1;
    }
    tg::io::writeFileAtomically(argv[2], tg::io::writePlanJson(out.plan));
    // The file reads back as the same plan.
    const tg::Plan back = tg::io::readPlanFile(argv[2]);
    if (back.segments.size() != out.plan.segments.size() ||
        back.cost.rolls != out.plan.cost.rolls) {
      std::fputs("consumer: the written plan does not read back\n", stderr);
      return 1;
    }
    std::printf(
        "consumer: planned, verified and wrote %zu segments through the installed package\n",
        out.plan.segments.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
