// Peer benchmark: the roadmap's air-only query against OMPL 1.5's geometric PRM and SPARStwo, in
// one run on the same generated worlds: time to first solution, solved %, path length.
// Both sides get the same start and goal (hover points above the scenario's start and goal) and
// the same validity test (ModeVisibility::airFree: body radius + aerial clearance from obstacles,
// ground and bounds); OMPL's motions are checked with World::segmentClear through a custom motion
// validator, ours with the same call inside the roadmap's air-air links.
// Output: one line per planner and family, medians over seeds (stdout), e.g.
//   peer_roadmap_ompl [seeds=20] [time_limit_s=1.0]
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "tensegrone/generate/generate.hpp"
#include "tensegrone/roadmap/roadmap.hpp"
#include "tensegrone/roadmap/visibility.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace tensegrone;

namespace {

struct Outcome {
  bool solved = false;
  double ms = 0.0;
  double length = 0.0;
};

Vec3 toVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return Vec3(r->values[0], r->values[1], r->values[2]);
}

class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const roadmap::ModeVisibility& vis)
      : ob::MotionValidator(si), vis_(vis) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const Vec3 p = toVec(a), q = toVec(b);
    const bool ok = vis_.airFree(q) && vis_.world().segmentClear(p, q, vis_.airRadius(), kAir);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last) const override {
    const bool ok = checkMotion(a, b);
    if (!ok) {
      si_->copyState(last.first, a);
      last.second = 0.0;
    }
    return ok;
  }

 private:
  const roadmap::ModeVisibility& vis_;
};

template <class Planner>
Outcome runOmpl(const world::World& world, const roadmap::ModeVisibility& vis, const Vec3& start,
                const Vec3& goal, double time_limit_s) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, world.bounds().min[i]);
    bounds.setHigh(i, world.bounds().max[i]);
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&vis](const ob::State* s) { return vis.airFree(toVec(s)); });
  ss.getSpaceInformation()->setMotionValidator(
      std::make_shared<SegmentValidator>(ss.getSpaceInformation(), vis));
  ob::ScopedState<> s(space), g(space);
  for (int i = 0; i < 3; ++i) {
    s[i] = start[i];
    g[i] = goal[i];
  }
  ss.setStartAndGoalStates(s, g);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation());
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  ss.setPlanner(std::make_shared<Planner>(ss.getSpaceInformation()));
  ss.setup();
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = ss.solve(time_limit_s);
  Outcome o;
  o.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  o.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (o.solved) o.length = ss.getSolutionPath().length();
  return o;
}

Outcome runOurs(const world::World& world, const roadmap::RoadmapQuery& query,
                const RoadmapSettings& settings, std::uint64_t seed, double time_limit_s) {
  Rng rng(seed);
  const auto t0 = std::chrono::steady_clock::now();
  const Roadmap r =
      roadmap::buildRoadmap(world, query, settings, rng, Termination::afterSeconds(time_limit_s));
  Outcome o;
  o.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  o.solved = !r.guide_paths.empty();
  if (o.solved) o.length = roadmap::polylineLength(r.guide_paths.front().legs.front().polyline);
  return o;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Tally {
  std::vector<double> ms, length;
  int solved = 0, runs = 0;
  void add(const Outcome& o) {
    ++runs;
    ms.push_back(o.ms);
    if (o.solved) {
      ++solved;
      length.push_back(o.length);
    }
  }
  void print(const std::string& family, const char* name) const {
    std::printf(
        "%-10s %-9s seeds %3d  solved %5.1f %%  median time %8.2f ms  median length %7.2f m\n",
        family.c_str(), name, runs, 100.0 * solved / std::max(runs, 1), median(ms), median(length));
  }
};

roadmap::RoadmapQuery airQuery(const Scenario& sc, const world::World& world) {
  const Tensegrity body(sc.robot.tensegrity);
  roadmap::RoadmapQuery q;
  q.can_roll = false;
  q.body_radius = body.boundingRadius();
  q.aerial_clearance = sc.robot.aerial.clearance;
  q.energy = sc.robot.energy;
  // Hover points 1 m above the air's floor over the start and goal (both sides start in the air).
  const double z = world.groundHeight() + q.body_radius + q.aerial_clearance + 1.0;
  q.start = Vec3(sc.start.position.x(), sc.start.position.y(), z);
  q.goal = Vec3(sc.goal.position.x(), sc.goal.position.y(), z);
  q.start_surface = kAir;
  q.goal_surface = kAir;
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const double time_limit_s = argc > 2 ? std::atof(argv[2]) : 1.0;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::printf(
      "OMPL version 1.5.2 (Debian); tensegrone roadmap air-only query; %d seeds, %.2f s limit\n",
      seeds, time_limit_s);
  for (const std::string family : {"city", "scale-100"}) {
    Tally ours, prm, spars;
    for (int seed = 1; seed <= seeds; ++seed) {
      const Scenario sc = generate::generateScenario(family, seed).scenario;
      const world::World world(sc.world);
      const roadmap::RoadmapQuery q = airQuery(sc, world);
      const roadmap::ModeVisibility vis(world, q);
      if (!vis.airFree(q.start) || !vis.airFree(q.goal))
        continue;  // hover point inside an obstacle
      ours.add(runOurs(world, q, sc.planner.roadmap, seed, time_limit_s));
      prm.add(runOmpl<og::PRM>(world, vis, q.start, q.goal, time_limit_s));
      spars.add(runOmpl<og::SPARStwo>(world, vis, q.start, q.goal, time_limit_s));
    }
    ours.print(family, "ours");
    prm.print(family, "PRM");
    spars.print(family, "SPARStwo");
  }
  return 0;
}
