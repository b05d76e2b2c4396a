// tensegrone.gait() and tensegrone.simulate(): the gait search and the simulation campaign of
// `tensegrone gait` and `tensegrone simulate` (docs/sim.md, docs/trace.md, docs/execute.md), with
// the GIL released and Ctrl-C stopping them (the runs' stop flag).
#include <algorithm>
#include <sstream>

#include "common.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/execute/executive.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/io/physics_read.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/sha256.hpp"
#include "tensegrone/sim/campaign.hpp"
#include "tensegrone/sim/gait.hpp"
#include "tensegrone/sim/simulator.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::python {
namespace {

using FacePair = std::pair<std::array<int, 3>, std::array<int, 3>>;

/// Bad arguments name the call and the argument, as a file's faults name the file and the field.
[[noreturn]] void badArgument(const std::string& call, const std::string& field,
                              const std::string& message) {
  throw InputError({Fault{"<" + call + ">", 0, 0, field, message}});
}

std::string faceText(const std::array<int, 3>& f) {
  return "(" + std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " + std::to_string(f[2]) +
         ")";
}

/// The body's roll indices of the asked rolls, in the body's order, each once.
std::vector<int> rollIndices(const Tensegrity& body, const std::vector<FacePair>& pairs) {
  std::vector<int> out;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const FaceNodes from{pairs[k].first[0], pairs[k].first[1], pairs[k].first[2]};
    const FaceNodes to{pairs[k].second[0], pairs[k].second[1], pairs[k].second[2]};
    int found = -1;
    for (std::size_t i = 0; i < body.rolls().size() && found < 0; ++i) {
      const Roll& r = body.rolls()[i];
      if (body.faces()[r.from] == from && body.faces()[r.to] == to) found = static_cast<int>(i);
    }
    if (found < 0) {
      badArgument("gait", "rolls[" + std::to_string(k) + "]",
                  faceText(pairs[k].first) + " -> " + faceText(pairs[k].second) +
                      " is no roll of this body (two adjacent faces, ascending node numbers)");
    }
    out.push_back(found);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The table of `tensegrone gait` (every directed roll, sim::findGait), or of the asked rolls
/// only, searched in the body's order with the commands found so far as known ones (as findGait
/// does), with the table's provenance.
GaitObject searchGait(const Scenario& sc, std::uint64_t seed,
                      const std::optional<std::vector<FacePair>>& rolls,
                      sim::GaitSearchSettings settings) {
  const PhysicsSpec physics = io::scenarioPhysics(sc);
  const Tensegrity body(sc.robot.tensegrity);
  const std::vector<int> only = rolls ? rollIndices(body, *rolls) : std::vector<int>{};
  GaitTable g;
  runInterruptible([&](const std::atomic<bool>& stop) {
    settings.stop = &stop;
    if (!rolls) {
      g = sim::findGait(sc, physics, seed, settings);
      return;
    }
    sim::GaitSearch search(body, physics, seed, settings);
    std::ostringstream text;
    text << sim::describe(settings) << " rolls=" << only.size() << " of " << body.rolls().size();
    g.search_settings = text.str();
    for (int r : only) g.rolls.push_back(search.search(r, g.rolls));
  });
  g.robot_sha256 = io::robotPhysicsSha256(sc.robot, physics);
  g.seed = seed;
  const std::string json = io::writeGaitJson(g);
  return GaitObject{std::move(g), io::sha256Hex(json), "<gait>"};
}

struct SimulateOptions {
  int runs = 1;
  std::uint64_t seed = 1;
  int run = 0;
  std::string perturb;
  bool closed_loop = false;
  std::string faults;
  std::string unknown_obstacles;
  std::optional<double> sensing_range;
  long max_steps = 20'000'000;
};

/// The checks of `tensegrone simulate`, in its order: the arguments, the plan against the
/// scenario, the gait table against the robot.
void checkSimulate(const Scenario& sc, const PlanObject& p, const GaitObject* gait,
                   const SimulateOptions& o) {
  constexpr int kMaxRuns = 1'000'000;
  if (o.runs < 1 || o.runs > kMaxRuns) badArgument("simulate", "runs", "must be from 1 to 1000000");
  if (o.run < 0 || o.run > kMaxRuns) badArgument("simulate", "run", "must be from 1 to 1000000");
  if (o.max_steps < 1 || o.max_steps > 2'000'000'000L)
    badArgument("simulate", "max_steps", "must be from 1 to 2000000000");
  if (o.sensing_range && !(*o.sensing_range > 0.0))
    badArgument("simulate", "sensing_range", "must be > 0");
  if (!o.closed_loop && !o.faults.empty())
    badArgument("simulate", "faults", "needs closed_loop=True");
  if (!o.closed_loop && !o.unknown_obstacles.empty())
    badArgument("simulate", "unknown_obstacles", "needs closed_loop=True");
  if (!sc.sha256.empty() && p.plan.scenario_sha256 != sc.sha256) {
    badArgument("simulate", "plan.scenario_sha256",
                "does not match the scenario's (the plan is for another scenario)");
  }
  if (gait == nullptr) return;
  sim::checkGait(gait->table, sc, gait->label);
  if (gait->table.robot_sha256 != io::robotPhysicsSha256(sc.robot, io::scenarioPhysics(sc))) {
    throw InputError({Fault{gait->label, 0, 0, "robot_sha256",
                            "the table was made for another robot or physics than the "
                            "scenario's (tensegrone.gait makes a new one)"}});
  }
}

sim::PerturbSpec perturbSpec(const std::string& text) {
  try {
    return sim::parsePerturb(text);
  } catch (const InputError& e) {
    std::string why = e.what();
    const std::string flag = "--perturb: ";
    if (why.rfind(flag, 0) == 0) why = why.substr(flag.size());
    badArgument("simulate", "perturb", why);
  }
}

TraceObject simulate(const Scenario& sc, const PlanObject& p, const GaitObject* given,
                     const SimulateOptions& o) {
  checkSimulate(sc, p, given, o);
  execute::ExecuteSettings es;
  es.faults = execute::parseFaults(o.faults, "<simulate>");
  sim::CampaignSettings cs;
  cs.perturb = perturbSpec(o.perturb);
  cs.runs = o.runs;
  cs.only_run = o.run;
  cs.seed = o.seed;
  cs.max_steps_per_run = o.max_steps;
  cs.plan_sha256 = planFileSha256(p);
  if (!o.unknown_obstacles.empty())
    es.unknown_obstacles = io::readObstacleFile(o.unknown_obstacles, sc.world.bounds);
  es.sensing_range_m = o.sensing_range ? *o.sensing_range : execute::defaultSensingRange(sc);
  // Without a table the search comes first, as `tensegrone simulate` does it (the run's seed).
  const GaitObject gait =
      given ? *given : searchGait(sc, o.seed, std::nullopt, sim::GaitSearchSettings{});
  cs.gait_sha256 = gait.sha256;
  const PhysicsSpec physics = io::scenarioPhysics(sc);
  const int keep = o.run > 0 ? o.run : 1;  // the run whose executed plan is kept
  TraceObject out;
  runInterruptible([&](const std::atomic<bool>& stop) {
    const sim::RunPlanFn run = [&](const Scenario& s, const Plan& plan, const GaitTable& g,
                                   const sim::RunSettings& rs) {
      sim::RunSettings stoppable = rs;
      stoppable.stop = &stop;
      if (!o.closed_loop) return sim::runPlan(s, plan, g, stoppable);
      execute::ClosedLoopRun r = execute::runClosedLoop(s, plan, g, stoppable, es);
      if (rs.run == keep) out.executed = PlanObject{std::move(r.executed), nullptr, 0.0, ""};
      return r.trace;
    };
    out.trace = sim::runCampaign(sc, p.plan, gait.table, physics, cs, run);
  });
  return out;
}

}  // namespace

void bindSimulate(py::module_& m) {
  m.def("_bad_argument", &badArgument, py::arg("call"), py::arg("field"), py::arg("message"),
        "Raises InputError naming <call> and the field, as the C++ checks do");
  m.def(
      "_gait",
      [](const Scenario& sc, std::uint64_t seed, std::optional<std::vector<FacePair>> rolls,
         int max_candidates_per_roll, double max_roll_s) {
        if (max_candidates_per_roll < 1)
          badArgument("gait", "max_candidates_per_roll", "must be >= 1");
        if (!(max_roll_s > 0.0)) badArgument("gait", "max_roll_s", "must be > 0");
        sim::GaitSearchSettings settings;
        settings.max_candidates_per_roll = max_candidates_per_roll;
        settings.max_roll_s = max_roll_s;
        return searchGait(sc, seed, rolls, settings);
      },
      py::arg("scenario"), py::arg("seed"), py::arg("rolls"), py::arg("max_candidates_per_roll"),
      py::arg("max_roll_s"));
  m.def(
      "_simulate",
      [](const Scenario& sc, const PlanObject& p, const GaitObject* gait, int runs,
         std::uint64_t seed, int run, const std::string& perturb, bool closed_loop,
         const std::string& faults, const std::string& unknown_obstacles,
         std::optional<double> sensing_range, long max_steps) {
        return simulate(sc, p, gait,
                        SimulateOptions{runs, seed, run, perturb, closed_loop, faults,
                                        unknown_obstacles, sensing_range, max_steps});
      },
      py::arg("scenario"), py::arg("plan"), py::arg("gait").none(true), py::arg("runs"),
      py::arg("seed"), py::arg("run"), py::arg("perturb"), py::arg("closed_loop"),
      py::arg("faults"), py::arg("unknown_obstacles"), py::arg("sensing_range"),
      py::arg("max_steps"));
}

}  // namespace tensegrone::python
