// Closed-loop leg repairs (docs/execute.md, docs/benchmarks.md "Closed loop"): on generated forest
// and city scenarios (seeds 1-3), the joint planner's plan; then, from seeded "measured" poses
// along each rolling leg (a planned step moved by N(0, 0.08 m) in x and y and N(0, 8 deg) in yaw,
// on its face, snapped to the resting pose), the executive's repair of the rest of that leg with
// the rolling planner, as the executive asks for it (a local rejoin of the rest of the leg a few
// rolls ahead, else the leg's end, a takeoff face when a flight follows, with the execution
// margin). One Repairer per scenario, made before the clock starts, as in a run. Counters: CPU
// ms per repair (median, p95, max), the fraction of repairs that found a path, the fraction that
// rejoined locally, and the mean rolls of a repaired leg (to the leg's end).
//
// Environment: TENSEGRONE_BENCH_POSES = measured poses per leg (default 8).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tensegrone/core/random.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/execute/detail/repair.hpp"
#include "tensegrone/execute/executive.hpp"
#include "tensegrone/generate/generate.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

using execute::detail::LegRequest;
using execute::detail::Repairer;
using execute::detail::sortedFace;

// TENSEGRONE_BENCH_SEEDS=A-B: the suites' seeds (default 1-3).
std::pair<std::uint64_t, std::uint64_t> seeds() {
  const char* v = std::getenv("TENSEGRONE_BENCH_SEEDS");
  if (v == nullptr) return {1, 3};
  const std::string s(v);
  const std::size_t dash = s.find('-');
  const auto a = static_cast<std::uint64_t>(std::max(1, std::atoi(s.c_str())));
  const auto b = dash == std::string::npos
                     ? a
                     : static_cast<std::uint64_t>(std::max(1, std::atoi(s.c_str() + dash + 1)));
  return {a, std::max(a, b)};
}

int posesPerLeg() {
  const char* v = std::getenv("TENSEGRONE_BENCH_POSES");
  return v != nullptr ? std::max(1, std::atoi(v)) : 8;
}

// A command for every directed roll: the repairs plan on the intact body.
GaitTable everyRoll(const Tensegrity& body) {
  GaitTable g;
  for (const Roll& r : body.rolls()) {
    GaitRoll c;
    c.from = sortedFace(body.faces()[r.from]);
    c.to = sortedFace(body.faces()[r.to]);
    g.rolls.push_back(c);
  }
  return g;
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double r = (static_cast<double>(v.size()) - 1.0) * p;
  const auto i = static_cast<std::size_t>(r);
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (v[j] - v[i]) * (r - static_cast<double>(i));
}

// The repair requests of one scenario: seeded measured poses along every rolling leg.
std::vector<LegRequest> requests(const Scenario& sc, const Plan& plan, std::uint64_t seed) {
  const Tensegrity body(sc.robot.tensegrity);
  const std::vector<FaceNodes> takeoff = body.takeoffFaces(sc.robot.tensegrity);
  Rng rng(seed, 11);
  std::vector<LegRequest> out;
  const int per_leg = posesPerLeg();
  for (std::size_t g = 0; g < plan.segments.size(); ++g) {
    if (plan.segments[g].mode() != Mode::kRoll) continue;
    const RollSegment& leg = plan.segments[g].roll();
    if (leg.steps.size() < 2) continue;
    const bool last = g + 1 == plan.segments.size();
    for (int k = 0; k < per_leg; ++k) {
      const std::size_t i = rng.uniformInt(leg.steps.size() - 1);
      const RollStep& s = leg.steps[i];
      Pose p;
      p.surface = leg.on;
      p.face = s.face;
      p.center = s.center;
      p.rotation = s.rotation;
      const double surface_z = body.worldNodes(p)[s.face[0]].z();
      const Vec2 xy = s.center.head<2>() + 0.08 * Vec2(rng.normal(), rng.normal());
      const double yaw = body.yawOf(p) + deg2rad(8.0 * rng.normal());
      LegRequest q;
      q.on = leg.on;
      q.start = body.restingPose(leg.on, surface_z, sortedFace(s.face), xy, yaw);
      q.takeoff = !last && plan.segments[g + 1].mode() == Mode::kFly;
      q.goal = last ? Vec2(sc.goal.position.head<2>()) : Vec2(leg.steps.back().center.head<2>());
      q.tolerance = last ? 0.6 * sc.goal.tolerance : std::max(0.15, 0.5 * sc.goal.tolerance);
      q.margin = execute::ExecuteSettings{}.execution_margin;
      q.ahead.assign(leg.steps.begin() + static_cast<long>(i) + 1, leg.steps.end());
      out.push_back(q);
    }
  }
  return out;
}

void legRepair(benchmark::State& state, const char* family) {
  std::vector<double> ms;
  int ok = 0, local = 0;
  double rolls = 0.0;
  for (auto _ : state) {
    for (std::uint64_t seed = seeds().first; seed <= seeds().second; ++seed) {
      state.PauseTiming();
      const Scenario sc = generate::generateScenario(family, seed).scenario;
      const planner::PlanOutcome o =
          planner::JointPlanner(sc).plan(Termination::afterSeconds(30.0));
      const std::vector<LegRequest> qs =
          o.solved() ? requests(sc, o.plan, seed) : std::vector<LegRequest>{};
      const Tensegrity body(sc.robot.tensegrity);
      Repairer repair(sc, everyRoll(body), seed, false);
      state.ResumeTiming();
      for (const LegRequest& q : qs) {
        const Stopwatch clock;
        const execute::detail::Repair r = repair.leg(q, 0.0);
        ms.push_back(clock.cpuMs());
        if (ms.back() > 20.0) {  // the slow ones, for where the p95 goes (docs/benchmarks.md)
          std::fprintf(stderr, "%s:%llu slow repair %.1f ms, %d runs: %s", family,
                       static_cast<unsigned long long>(seed), ms.back(), r.attempts,
                       r.change.c_str());
          for (const std::string& f : r.failed) std::fprintf(stderr, " | %s", f.c_str());
          std::fprintf(stderr, " | %s, %zu ahead", r.stages.c_str(), q.ahead.size());
          std::fprintf(stderr, "\n");
        }
        ok += r.ok ? 1 : 0;
        rolls += r.ok ? static_cast<double>(r.steps.size() - 1) : 0.0;
        local += r.ok && r.change.find("rejoining") != std::string::npos ? 1 : 0;
      }
    }
  }
  state.counters["repairs"] = static_cast<double>(ms.size());
  state.counters["ok"] =
      ms.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(ms.size());
  state.counters["rolls_mean"] = ok > 0 ? rolls / ok : 0.0;
  state.counters["local"] =
      ms.empty() ? 0.0 : static_cast<double>(local) / static_cast<double>(ms.size());
  state.counters["cpu_ms_median"] = quantile(ms, 0.5);
  state.counters["cpu_ms_p95"] = quantile(ms, 0.95);
  state.counters["cpu_ms_max"] = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
}

BENCHMARK_CAPTURE(legRepair, forest, "forest")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(legRepair, city, "city")->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tensegrone
