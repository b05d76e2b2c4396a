// tensegrone simulate SCENARIO PLAN.json -o TRACE.json: executes the plan open loop in simulation,
// N runs in perturbed worlds, and writes the trace (tensegrone-trace/1, docs/trace.md). Exit 0 when
// every run executed, whatever its verdict.
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "scenario_loading.hpp"
#include "sim_inputs.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/execute/executive.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/sha256.hpp"
#include "tensegrone/io/trace_json.hpp"
#include "tensegrone/sim/campaign.hpp"
#include "tensegrone/sim/simulator.hpp"

namespace tensegrone::cli {
namespace {

struct SimulateArgs {
  std::string scenario, plan, output, perturb, gait;
  bool closed_loop = false;                         // docs/execute.md
  std::string executed, faults, unknown_obstacles;  // closed loop only
  std::string fault_libraries;
  double sensing_range = 0.0;
  double margin = -1.0;  // closed loop: the execution margin (docs/execute.md); < 0 = default
  int runs = 1;
  int run = 0;
  std::uint64_t seed = 1;
  long max_steps = 20'000'000;
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int runSimulate(const SimulateArgs& args) {
  refuseToOverwriteInputs({args.output, args.executed},
                          {args.scenario, args.plan, args.gait, args.unknown_obstacles});
  if (!args.closed_loop &&
      (!args.executed.empty() || !args.faults.empty() || !args.unknown_obstacles.empty() ||
       args.margin >= 0.0 || !args.fault_libraries.empty()))
    throw InputError(
        "--executed, --faults, --unknown-obstacles, --execution-margin and --fault-libraries "
        "need --closed-loop");
  execute::ExecuteSettings es;
  es.faults = execute::parseFaults(args.faults);
  sim::CampaignSettings cs;
  cs.perturb = sim::parsePerturb(args.perturb);  // a bad SPEC fails before any work
  cs.runs = args.runs;
  cs.only_run = args.run;
  cs.seed = args.seed;
  cs.max_steps_per_run = args.max_steps;
  const std::string plan_text = io::readFile(args.plan);
  const Plan plan = io::parsePlanJson(plan_text, args.plan);
  SimInputs in = loadSimInputs(args.scenario, args.gait, args.seed, "simulate");
  if (!in.scenario.sha256.empty() && plan.scenario_sha256 != in.scenario.sha256) {
    throw InputError(
        {Fault{args.plan, 0, 0, "scenario_sha256",
               "does not match " + args.scenario + " (the plan is for another scenario)"}});
  }
  if (!args.unknown_obstacles.empty())
    es.unknown_obstacles = io::readObstacleFile(args.unknown_obstacles, in.scenario.world.bounds);
  if (args.margin >= 0.0) es.execution_margin = args.margin;
  if (!args.fault_libraries.empty())
    es.fault_libraries = execute::readFaultLibraries(args.fault_libraries, in.scenario, in.physics);
  es.sensing_range_m =
      args.sensing_range > 0.0 ? args.sensing_range : execute::sensingRange(in.scenario);
  const int keep = args.run > 0 ? args.run : 1;  // the run whose executed plan is written
  Plan executed;
  const sim::RunPlanFn closed = [&](const Scenario& s, const Plan& p, const GaitTable& g,
                                    const sim::RunSettings& rs) {
    execute::ClosedLoopRun r = execute::runClosedLoop(s, p, g, rs, es);
    if (rs.run == keep) executed = std::move(r.executed);
    return r.trace;
  };
  cs.plan_sha256 = io::sha256Hex(plan_text);
  cs.gait_sha256 = in.gait_sha256;
  ProgressBar bar("runs");
  cs.progress = [&bar](int done, int total) { bar(done, total); };
  const Trace t = sim::runCampaign(in.scenario, plan, in.gait, in.physics, cs,
                                   args.closed_loop ? closed : sim::RunPlanFn(sim::runPlan));
  io::writeFileAtomically(args.output, io::writeTraceJson(t));
  if (!args.executed.empty()) io::writeFileAtomically(args.executed, io::writePlanJson(executed));
  const TraceSummary& s = t.summary;
  std::cout << args.output << ": " << s.runs << (s.runs == 1 ? " run" : " runs") << ", success "
            << fixed(100.0 * s.success_rate, 1) << " %, end error median "
            << fixed(s.end_error_m.median, 3) << " m (p95 " << fixed(s.end_error_m.p95, 3)
            << " m), " << fixed(s.sim_s, 1) << " s simulated in " << fixed(t.timing.wall_s, 1)
            << " s (" << fixed(t.timing.real_time_factor, 1) << "x real time)\n";
  if (args.closed_loop) {
    std::vector<double> ms;
    for (const RunTrace& r : t.runs)
      for (const ReplanRecord& p : r.replans) ms.push_back(p.planning_ms);
    const Quantiles q = sim::quantiles(ms);
    std::cout << "closed loop: " << ms.size() << (ms.size() == 1 ? " replan" : " replans")
              << ", planning time median " << fixed(q.median, 1) << " ms (p95 " << fixed(q.p95, 1)
              << " ms)\n";
  }
  return kExitOk;
}

const bool registered = registerCommand(
    {"simulate", "Execute a plan open loop in simulation, N perturbed runs (writes a trace)",
     [](CLI::App& sub) {
       auto args = std::make_shared<SimulateArgs>();
       sub.add_option("scenario", args->scenario, "Scenario file (tensegrone-scenario/1)")
           ->required();
       sub.add_option("plan", args->plan, "Plan file (tensegrone-plan/1)")->required();
       sub.add_option("-o,--output", args->output, "Trace file to write (tensegrone-trace/1)")
           ->required();
       sub.add_option("--runs", args->runs, "Number of runs (default 1)")
           ->check(CLI::Range(1, 1000000));
       sub.add_option("--seed", args->seed, "Campaign seed S: run k uses seed f(S, k) (default 1)");
       sub.add_option("--run", args->run,
                      "Execute run K alone (the same record as in any campaign)")
           ->check(CLI::Range(1, 1000000));
       sub.add_option("--perturb", args->perturb,
                      "name=low:high,... or default (docs/sim.md lists the names)");
       sub.add_option("--gait", args->gait, "Gait table (tensegrone-gait/1); else searched first");
       sub.add_flag("--closed-loop", args->closed_loop,
                    "Watch every roll and landing and replan when off the plan (docs/execute.md)");
       sub.add_option("--executed", args->executed,
                      "Write the motion run K (--run, else 1) really made (tensegrone-plan/1)");
       sub.add_option(
           "--faults", args->faults,
           "cable_break:C@roll:K, cable_stuck:C@t:T, gust:FX:FY:FZ@t:T:D, roll_fail@roll:K");
       sub.add_option("--unknown-obstacles", args->unknown_obstacles,
                      "YAML obstacles: list in the simulated world only; the robot senses them");
       sub.add_option(
              "--sensing-range", args->sensing_range,
              "Metres within which the robot sees an obstacle (default: robot.sensing.range_m)")
           ->check(CLI::PositiveNumber);
       sub.add_option("--execution-margin", args->margin,
                      "Metres added to the rolling clearance of the closed loop's roll checks and "
                      "repairs (default 0.05)")
           ->check(CLI::NonNegativeNumber);
       sub.add_option("--fault-libraries", args->fault_libraries,
                      "Folder of damaged bodies' libraries (cable_break-C.json, calibrate "
                      "--faults) to switch to once the suspect fault is identified");
       sub.add_option("--max-steps", args->max_steps, "Cap on simulation steps per run")
           ->check(CLI::Range(1L, 2'000'000'000L));
       return [args]() { return runSimulate(*args); };
     }});

}  // namespace
}  // namespace tensegrone::cli
