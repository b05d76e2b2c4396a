// tensegrone plan SCENARIO -o PLAN.json: plans, checks the plan with the independent verifier,
// writes it.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "scenario_loading.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/roadmap_json.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/verify/plan_check.hpp"

namespace tensegrone::cli {
namespace {

struct PlanArgs {
  std::string scenario, output, csv_dir, roadmap;
  std::optional<std::uint64_t> seed;
  std::optional<double> time_limit;
  std::optional<int> improve;
  bool verbose = false;
};

std::string fixed(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void printSummary(const Plan& plan, std::ostream& os) {
  os << "plan: " << plan.segments.size() << " segments, energy " << fixed(plan.cost.energy) << ", "
     << plan.cost.rolls << " rolls (" << fixed(plan.cost.roll_length_m) << " m), "
     << plan.cost.flights << " flights (" << fixed(plan.cost.fly_length_m) << " m), "
     << fixed(plan.cost.duration_s, 1) << " s\n";
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const Segment& s = plan.segments[i];
    if (s.mode() == Mode::kRoll) {
      os << "  " << i << " roll on "
         << (s.roll().on == kGround ? std::string("ground") : std::to_string(s.roll().on)) << ": "
         << (s.roll().steps.size() - 1) << " rolls\n";
    } else {
      os << "  " << i << " fly: " << s.fly().control_points.size() << " control points, "
         << fixed((s.fly().control_points.size() - s.fly().degree) * s.fly().knot_interval_s, 1)
         << " s\n";
    }
  }
  const auto& t = plan.timing;
  os << "time (ms): world " << fixed(t.world) << ", roadmap " << fixed(t.roadmap) << ", rolling "
     << fixed(t.rolling) << ", aerial " << fixed(t.aerial) << ", total " << fixed(t.total)
     << " (stopped by " << io::toText(plan.stopped_by) << ")\n";
}

/// Controller setpoints: the rolling step sequence and the flight samples on the plan's clock.
void writeCsv(const Plan& plan, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ostringstream roll, fly;
  roll << "segment,step,t,primitive,face0,face1,face2,cx,cy,cz,qw,qx,qy,qz\n";
  fly << "segment,t,px,py,pz,vx,vy,vz,ax,ay,az\n";
  roll.precision(17);
  fly.precision(17);
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const Segment& s = plan.segments[i];
    if (s.mode() == Mode::kRoll) {
      for (std::size_t k = 0; k < s.roll().steps.size(); ++k) {
        const RollStep& st = s.roll().steps[k];
        roll << i << ',' << k << ',' << st.t << ',' << st.primitive << ',' << st.face[0] << ','
             << st.face[1] << ',' << st.face[2] << ',' << st.center.x() << ',' << st.center.y()
             << ',' << st.center.z() << ',' << st.rotation.w() << ',' << st.rotation.x() << ','
             << st.rotation.y() << ',' << st.rotation.z() << '\n';
      }
    } else {
      for (const FlySample& x : s.fly().samples) {
        fly << i << ',' << s.fly().t0 + x.t;
        for (const Vec3* v : {&x.p, &x.v, &x.a})
          fly << ',' << v->x() << ',' << v->y() << ',' << v->z();
        fly << '\n';
      }
    }
  }
  io::writeFileAtomically(dir + "/rolling.csv", roll.str());
  io::writeFileAtomically(dir + "/flight.csv", fly.str());
}

int runPlan(const PlanArgs& args) {
  refuseToOverwriteInputs({args.output, args.roadmap}, {args.scenario});
  CheckedScenario checked = loadCheckedScenario(args.scenario);
  Scenario& sc = checked.scenario;
  if (args.seed) sc.planner.seed = *args.seed;
  if (args.time_limit) sc.planner.time_limit_s = *args.time_limit;
  if (args.improve) sc.planner.improve_attempts = *args.improve;
  // The limit covers what the JointPlanner's constructor builds (the world was built to check the
  // scenario, before the limit is known).
  const Termination limit = Termination::afterSeconds(sc.planner.time_limit_s);
  planner::JointPlanner jp(sc, std::move(checked.world), checked.world_ms);
  const planner::PlanOutcome out = jp.plan(limit);
  if (args.verbose) {
    std::cerr << "roadmap: " << out.roadmap.nodes.size() << " nodes, " << out.roadmap.edges.size()
              << " edges, " << out.roadmap.guide_paths.size() << " guide paths\n";
    for (const auto& a : out.plan.attempts) std::cerr << "  attempt: " << a << '\n';
  }
  if (!args.roadmap.empty())
    io::writeRoadmapFile(args.roadmap, out.roadmap, sc.name, sc.planner.seed);
  if (!out.solved()) {
    std::cerr << "tensegrone plan: no plan: " << out.reason << '\n';
    return kExitNoPlan;
  }
  const auto violations = verify::verifyPlan(sc, jp.world(), out.plan);
  if (!violations.empty()) {
    for (const auto& v : violations) std::cerr << "  " << v.str() << '\n';
    std::cerr << "tensegrone plan: internal error: the plan fails verification ("
              << violations.size() << " violations); nothing written\n";
    return kExitInternal;
  }
  io::writeFileAtomically(args.output, io::writePlanJson(out.plan));
  if (!args.csv_dir.empty()) writeCsv(out.plan, args.csv_dir);
  printSummary(out.plan, std::cout);
  std::cout << "wrote " << args.output << '\n';
  return kExitOk;
}

const bool registered = registerCommand(
    {"plan", "Plan a scenario and write the plan file (exit 3 when no plan exists)",
     [](CLI::App& sub) {
       auto args = std::make_shared<PlanArgs>();
       sub.add_option("scenario", args->scenario, "Scenario file (tensegrone-scenario/1)")
           ->required();
       sub.add_option("-o,--output", args->output, "Plan file to write (tensegrone-plan/1)")
           ->required();
       sub.add_option("--seed", args->seed, "Overrides planner.seed");
       sub.add_option("--time-limit", args->time_limit, "Overrides planner.time_limit_s (seconds)")
           ->check(CLI::PositiveNumber);
       sub.add_option("--improve", args->improve,
                      "Anytime: further guide paths tried after the first plan (default 3; 0 = "
                      "the first plan)")
           ->check(CLI::NonNegativeNumber);
       sub.add_option("--roadmap", args->roadmap,
                      "Also write the roadmap the planner searched (JSON)");
       sub.add_option("--csv", args->csv_dir,
                      "Also write controller setpoints (CSV) into this folder");
       sub.add_flag("--verbose", args->verbose, "Print the roadmap and every attempt");
       return [args]() { return runPlan(*args); };
     }});

}  // namespace
}  // namespace tensegrone::cli
