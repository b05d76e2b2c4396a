#pragma once
// Rolling peer: OMPL 1.5 control::SST driven by our primitives as a discrete control set
// (rolling_peers.cpp describes the model).
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/DiscreteStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

#include "peer_runs.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace tensegrone::bench {

/// The contact face: a discrete space whose distance is 0 for the same face, else 1.
class FaceSpace : public ob::DiscreteStateSpace {
 public:
  FaceSpace() : ob::DiscreteStateSpace(0, Tensegrity::kFaces - 1) {}
  double distance(const ob::State* a, const ob::State* b) const override {
    return a->as<StateType>()->value == b->as<StateType>()->value ? 0.0 : 1.0;
  }
  double getMaximumExtent() const override { return 1.0; }
};

// Subspaces of the compound state: SE2, face, roll counter (weight 0; -1 marks a rejected roll).
constexpr unsigned kSe2 = 0, kFace = 1, kCount = 2;

inline PlanarState readState(const ob::State* s) {
  const auto* cs = s->as<ob::CompoundState>();
  const auto* se2 = cs->as<ob::SE2StateSpace::StateType>(kSe2);
  return {Vec2(se2->getX(), se2->getY()), se2->getYaw(),
          cs->as<ob::DiscreteStateSpace::StateType>(kFace)->value};
}

inline double& rollCount(ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kCount)->values[0];
}
inline double rollCount(const ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kCount)->values[0];
}

inline void writeState(const PlanarState& p, double rolls, ob::State* s) {
  auto* cs = s->as<ob::CompoundState>();
  auto* se2 = cs->as<ob::SE2StateSpace::StateType>(kSe2);
  se2->setXY(p.xy.x(), p.xy.y());
  se2->setYaw(wrapAngle(p.yaw));
  cs->as<ob::DiscreteStateSpace::StateType>(kFace)->value = p.face;
  rollCount(s) = rolls;
}

/// Heading weighs 0.1 m per rad and a different face 0.3 m (more than the witness radius, so
/// states on different faces never share a witness); the roll counter does not count.
inline ob::StateSpacePtr makeStateSpace(const Aabb& bounds) {
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0, bounds.min.x());
  b.setLow(1, bounds.min.y());
  b.setHigh(0, bounds.max.x());
  b.setHigh(1, bounds.max.y());
  se2->setBounds(b);
  se2->setSubspaceWeight(1, 0.1);
  auto count = std::make_shared<ob::RealVectorStateSpace>(1);
  count->setBounds(-1.0, 1e6);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se2, 1.0);
  space->addSubspace(std::make_shared<FaceSpace>(), 0.3);
  space->addSubspace(count, 0.0);
  space->lock();
  return space;
}

/// Within the tolerance of the goal AND on a takeoff face; samples such states for goal bias.
/// `on_first` sees the first state found in the goal (SST tests each new tree node once, so this is
/// its first solution; OMPL 1.5's SST has no intermediate-solution callback).
class TakeoffGoal : public ob::GoalSampleableRegion {
 public:
  TakeoffGoal(const ob::SpaceInformationPtr& si, const rolling::RollGoal& goal,
              std::function<void(const ob::State*)> on_first)
      : ob::GoalSampleableRegion(si), goal_(goal), on_first_(std::move(on_first)) {
    setThreshold(1e-9);  // GoalRegion is satisfied when distanceGoal < threshold
  }
  using ob::GoalSampleableRegion::isSatisfied;
  bool isSatisfied(const ob::State* s, double* distance) const override {
    const bool in = ob::GoalSampleableRegion::isSatisfied(s, distance);
    if (in && !found_) {
      found_ = true;
      on_first_(s);
    }
    return in;
  }
  double distanceGoal(const ob::State* s) const override {
    const PlanarState p = readState(s);
    return goal_.gap(p.xy) + (goal_.faceOk(p.face) ? 0.0 : 0.01);
  }
  void sampleGoal(ob::State* s) const override {
    const double r = goal_.tolerance * std::sqrt(rng_.uniform01());
    const double a = rng_.uniform01() * 2 * kPi;
    PlanarState p{goal_.xy + r * Vec2(std::cos(a), std::sin(a)), rng_.uniformReal(-kPi, kPi),
                  goal_.faces[rng_.uniformInt(0, static_cast<int>(goal_.faces.size()) - 1)]};
    writeState(p, 0.0, s);
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  rolling::RollGoal goal_;
  std::function<void(const ob::State*)> on_first_;
  mutable bool found_ = false;
  mutable ompl::RNG rng_;
};

/// Cost = rolls (the counter's increase along a motion).
class RollsObjective : public ob::OptimizationObjective {
 public:
  explicit RollsObjective(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {
    description_ = "rolls";
  }
  ob::Cost stateCost(const ob::State*) const override { return ob::Cost(0.0); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(rollCount(b) - rollCount(a));
  }
};

/// Control k from a face = its instance k mod count (closed faces have 6, open faces 3).
inline void propagate(const rolling::RollSpace& space, const ob::State* from, const oc::Control* u,
                      ob::State* to) {
  const double rolls = rollCount(from);
  const PlanarState s = readState(from);
  if (rolls < 0) {
    writeState(s, -1.0, to);
    return;
  }
  const std::vector<Control>& controls = space.library().controls(s.face);
  const int k = u->as<oc::DiscreteControlSpace::ControlType>()->value;
  const Control& c = controls[static_cast<std::size_t>(k) % controls.size()];
  std::vector<PlanarState> states;
  if (!space.apply(s, c, &states)) {
    writeState(s, -1.0, to);
    return;
  }
  writeState(states.back(), rolls + static_cast<double>(states.size()), to);
}

/// OMPL's control::SST set up on one leg, with SST's radii and goal bias set to ours (δ_BN, δ_s).
class SstPeer {
 public:
  explicit SstPeer(const LegContext& c)
      : c_(c),
        collision_(c.world, c.t, kGround, c.spec.clearance),
        space_(c.t, c.library, collision_),
        ss_(std::make_shared<oc::DiscreteControlSpace>(makeStateSpace(c.world.bounds()), 0, 5)) {
    ss_.setStateValidityChecker([](const ob::State* s) { return rollCount(s) >= 0.0; });
    ss_.setStatePropagator([this](const ob::State* from, const oc::Control* u, double,
                                  ob::State* to) { propagate(space_, from, u, to); });
    const oc::SpaceInformationPtr& si = ss_.getSpaceInformation();
    si->setPropagationStepSize(1.0);
    si->setMinMaxControlDuration(1, RollingSettings().max_steps);  // like Alg. 8's step counts
    ob::ScopedState<> start(ss_.getStateSpace());
    writeState(planarState(c.t, c.leg.start), 0.0, start.get());
    ss_.setStartState(start);
    ss_.setOptimizationObjective(std::make_shared<RollsObjective>(si));
    auto sst = std::make_shared<oc::SST>(si);
    const RollingSettings ours;
    sst->setSelectionRadius(ours.delta_bn);
    sst->setPruningRadius(ours.delta_s);
    sst->setGoalBias(ours.goal_bias);
    ss_.setPlanner(sst);
  }

  /// Runs for `limit_s` of this thread's CPU time (the machine is shared; a wall limit would give
  /// SST a fraction of a core): `first` = its first solution (times until then), `last` = the
  /// best one at the limit (times of the whole run).
  void run(double limit_s, Run* first, Run* last) {
    const Stopwatch watch;
    ss_.setGoal(
        std::make_shared<TakeoffGoal>(ss_.getSpaceInformation(), c_.goal, [&](const ob::State* s) {
          watch.stop(first);
          first->planned = first->ok = c_.goal.reached(readState(s));
          first->rolls = static_cast<int>(std::lround(rollCount(s)));
        }));
    const ob::PlannerStatus status =
        ss_.solve(ob::PlannerTerminationCondition([&] { return watch.cpuMs() > 1e3 * limit_s; }));
    watch.stop(last);
    if (!first->planned) watch.stop(first);
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
      const ob::State* end = ss_.getSolutionPath().getStates().back();
      last->planned = last->ok = c_.goal.reached(readState(end));
      last->rolls = static_cast<int>(std::lround(rollCount(end)));
    }
  }

 private:
  const LegContext& c_;
  const rolling::RollingCollision collision_;
  const rolling::RollSpace space_;
  oc::SimpleSetup ss_;
};

}  // namespace tensegrone::bench
