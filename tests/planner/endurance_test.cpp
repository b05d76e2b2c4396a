// Endurance (docs/energy.md, "Endurance"): with robot.energy.max_roll_s set, the planner trades
// rolling for flight where that fits both budgets, and refuses with the reason (exit 3) where
// nothing fits. The oracle for a plan's rolling time is counted here from its steps: geometric
// rolls last roll_s each.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/planner/joint_planner.hpp"

namespace tensegrone::planner {
namespace {

/// An empty 30 x 10 m floor: start at (2, 5) on a takeoff face, goal 22 m east on the ground.
Scenario openFloor() {
  Scenario sc;
  sc.name = "endurance";
  sc.world.bounds = Aabb{Vec3(0, 0, 0), Vec3(30, 10, 6)};
  sc.start.position = Vec2(2, 5);
  sc.start.face = {0, 9, 10};
  sc.goal.position = Vec3(24, 5, 0);
  sc.robot.tensegrity.roll_s = 1.5;  // not the default, so a duration taken as 1 s shows
  sc.planner.time_limit_s = 20.0;
  return sc;
}

struct Times {
  int rolls = 0;
  double roll_s = 0.0, flight_s = 0.0;
};

/// Rolling time by hand: every step after a segment's step 0 is one roll of roll_s.
Times timesOf(const Scenario& sc, const Plan& plan) {
  Times t;
  for (const Segment& s : plan.segments) {
    if (s.mode() == Mode::kRoll) {
      t.rolls += static_cast<int>(s.roll().steps.size()) - 1;
    } else {
      t.flight_s += (static_cast<double>(s.fly().control_points.size()) - s.fly().degree) *
                    s.fly().knot_interval_s;
    }
  }
  t.roll_s = t.rolls * sc.robot.tensegrity.roll_s;
  return t;
}

PlanOutcome planOf(const Scenario& sc) {
  return JointPlanner(sc).plan(Termination::afterSeconds(sc.planner.time_limit_s));
}

TEST(Endurance, RollingBeyondMaxRollIsTradedForAFlight) {
  Scenario sc = openFloor();
  const PlanOutcome free_run = planOf(sc);
  ASSERT_TRUE(free_run.solved()) << free_run.reason;
  const Times rolled = timesOf(sc, free_run.plan);
  ASSERT_EQ(free_run.plan.cost.flights, 0);  // 22 m of rolling is far cheaper than a flight
  ASSERT_GT(rolled.rolls, 22 / 0.8);         // no roll moves the centre a rod length
  EXPECT_EQ(free_run.plan.cost.rolls, rolled.rolls);
  EXPECT_NEAR(free_run.plan.cost.duration_s, rolled.roll_s, 1e-9);

  sc.robot.energy.max_roll_s = 0.5 * rolled.roll_s;
  const PlanOutcome bound = planOf(sc);
  ASSERT_TRUE(bound.solved()) << bound.reason;
  const Times t = timesOf(sc, bound.plan);
  EXPECT_GE(bound.plan.cost.flights, 1);
  EXPECT_LE(t.roll_s, sc.robot.energy.max_roll_s);
  EXPECT_LE(t.flight_s, sc.robot.aerial.max_flight_s);
  EXPECT_GT(bound.plan.cost.energy, free_run.plan.cost.energy);  // the flight costs more
  EXPECT_NEAR(bound.plan.cost.duration_s, t.roll_s + t.flight_s, 1e-9);
}

TEST(Endurance, NothingFitsBothBudgetsIsRefusedWithTheReason) {
  Scenario sc = openFloor();
  sc.robot.energy.max_roll_s = 10.0;   // ~7 rolls of 1.5 s: 22 m needs far more
  sc.robot.aerial.max_flight_s = 4.0;  // 22 m at <= 2 m/s takes more than 11 s
  const PlanOutcome out = planOf(sc);
  ASSERT_FALSE(out.solved());
  EXPECT_NE(out.reason.find("endurance"), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("max_roll_s 10 s"), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("max_flight_s 4 s"), std::string::npos) << out.reason;

  // The command line refuses it the same way: no plan, exit 3, the reason on stderr.
  const std::string dir = ::testing::TempDir();
  const std::string yaml = dir + "/endurance_refused.yaml", err = dir + "/endurance_refused.err";
  std::ofstream(yaml) << io::writeScenario(sc);
  const std::string cmd = std::string(TENSEGRONE_CLI) + " plan " + yaml + " -o " + dir +
                          "/endurance_refused.plan.json 2>" + err + " >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("no plan within the robot's endurance"), std::string::npos) << text;
}

}  // namespace
}  // namespace tensegrone::planner
