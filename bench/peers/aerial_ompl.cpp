// Peer: OMPL 1.5 RRT* and BIT* on the same aerial legs as bench_aerial (the body centre in R^3 with
// the same inflated-radius validity as our A*, checked with the exact shapes), between the same
// climb and descent tops. Reports, medians over seeds: time to first solution (cost threshold
// infinite) and path length after a fixed budget, against our A* + longest-visible-path reduction
// (its key-point polyline) in the same run. Run: build/bin/peer_aerial_ompl [budget_s]
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <string>
#include <vector>

#include "aerial_legs.hpp"
#include "tensegrone/aerial/time_allocation.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using tensegrone::Vec3;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// This thread's CPU time: the machine is shared, so wall time would count other programs too.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct PeerRun {
  bool solved = false;
  double first_ms = 0.0;
  double length = 0.0;
};

og::SimpleSetup makeSetup(const tensegrone::world::World& w, const Vec3& a, const Vec3& b) {
  const double r = tensegrone::bench::kAerialRobot.bounding_radius;
  const double R = r + tensegrone::bench::kAerialRobot.limits.clearance;
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, w.bounds().min[i] + (i == 2 ? R : r));
    bounds.setHigh(i, w.bounds().max[i] - r);
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&w, R](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return w.signedDistanceUpTo(Vec3(v->values[0], v->values[1], v->values[2]), R + 1e-3) > R;
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.002);  // about 0.1 m in this space
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < 3; ++i) start[i] = a[i], goal[i] = b[i];
  ss.setStartAndGoalStates(start, goal);
  return ss;
}

template <class Planner>
PeerRun runPeer(const tensegrone::world::World& w, const Vec3& a, const Vec3& b, double budget_s,
                bool first) {
  og::SimpleSetup ss = makeSetup(w, a, b);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation());
  if (first) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  ss.setPlanner(std::make_shared<Planner>(ss.getSpaceInformation()));
  ss.setup();
  const double t0 = threadCpuMs();
  const ob::PlannerStatus status = ss.solve(budget_s);
  PeerRun run;
  run.first_ms = threadCpuMs() - t0;
  run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (run.solved) run.length = ss.getSolutionPath().length();
  return run;
}

void report(const char* name, double length, const std::vector<PeerRun>& firsts,
            const std::vector<PeerRun>& budgeted, const std::vector<double>& ours_len) {
  std::vector<double> first_ms, ratio;
  int solved = 0;
  for (std::size_t i = 0; i < firsts.size(); ++i) {
    if (firsts[i].solved) first_ms.push_back(firsts[i].first_ms);
    if (budgeted[i].solved) {
      ++solved;
      ratio.push_back(budgeted[i].length / ours_len[i]);
    }
  }
  std::printf("| %2.0f m | %-7s | %zu | %5.1f | %7.2f | %5.3f |\n", length, name, firsts.size(),
              firsts.empty() ? 0.0 : 100.0 * solved / firsts.size(), median(first_ms),
              median(ratio));
}

}  // namespace

int main(int argc, char** argv) {
  const double budget_s = argc > 1 ? std::atof(argv[1]) : 0.1;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);
  std::printf(
      "OMPL peers, budget %.3f s; ratio = peer path length after the budget / ours (distance field "
      "+ A* + pruning: our polyline); 'ours, flight' adds the optimization (the whole B-spline "
      "flight); times: thread CPU ms\n",
      budget_s);
  std::printf(
      "| leg | planner | legs | solved %% | first solution ms (median) | length ratio (median) "
      "|\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (double length : {10.0, 20.0, 40.0}) {
    std::vector<PeerRun> rrt_first, rrt_budget, bit_first, bit_budget;
    std::vector<double> ours_len, ours_ms, flight_ms;
    int attempted = 0;
    for (int seed = 1; seed <= 21; ++seed) {
      tensegrone::Rng rng(static_cast<std::uint64_t>(seed), 5);
      const tensegrone::world::World w(tensegrone::bench::cityWorld(rng));
      tensegrone::aerial::AerialRequest req;
      if (!tensegrone::bench::cityLeg(rng, w, length, req)) continue;
      ++attempted;
      const auto ours =
          tensegrone::aerial::planFlight(w, req, tensegrone::bench::kAerialRobot,
                                         tensegrone::AerialSettings(), tensegrone::Termination());
      if (!ours.ok() || ours.key_points.size() < 4) continue;
      // Our reduced path between the climb and descent tops (key points without the rest centres).
      const std::vector<Vec3> keys(ours.key_points.begin() + 1, ours.key_points.end() - 1);
      const Vec3 a = keys.front(), b = keys.back();
      ours_len.push_back(tensegrone::aerial::polylineLength(keys));
      ours_ms.push_back(ours.esdf_cpu_ms + ours.astar_cpu_ms + ours.prune_cpu_ms);
      flight_ms.push_back(ours_ms.back() + ours.optimize_cpu_ms);
      rrt_first.push_back(runPeer<og::RRTstar>(w, a, b, budget_s, true));
      rrt_budget.push_back(runPeer<og::RRTstar>(w, a, b, budget_s, false));
      bit_first.push_back(runPeer<og::BITstar>(w, a, b, budget_s, true));
      bit_budget.push_back(runPeer<og::BITstar>(w, a, b, budget_s, false));
    }
    std::printf("| %2.0f m | ours    | %d | %5.1f | %7.2f | 1.000 |\n", length, attempted,
                attempted ? 100.0 * ours_len.size() / attempted : 0.0, median(ours_ms));
    std::printf("| %2.0f m | ours, flight | %d | %5.1f | %7.2f | |\n", length, attempted,
                attempted ? 100.0 * ours_len.size() / attempted : 0.0, median(flight_ms));
    report("RRT*", length, rrt_first, rrt_budget, ours_len);
    report("BIT*", length, bit_first, bit_budget, ours_len);
  }
  return 0;
}
