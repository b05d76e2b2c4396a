#include "tensegrone/planner/joint_planner.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "tensegrone/generate/generate.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

std::string scenarioPath(const std::string& name) {
  return std::string(TENSEGRONE_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

/// Plans with budgets only (no deadline), so results are deterministic.
planner::PlanOutcome planScenario(const Scenario& sc) {
  planner::JointPlanner jp(sc);
  return jp.plan(Termination());
}

std::string violations(const Scenario& sc, const Plan& plan) {
  const world::World w(sc.world);
  std::string s;
  for (const auto& v : verify::verifyPlan(sc, w, plan)) s += v.str() + "\n";
  return s;
}

/// The plan file with the timing fields blanked: what must be byte-identical across runs.
std::string withoutTimings(Plan p) {
  p.timing = PlanTiming{};
  return io::writePlanJson(p);
}

bool flies(const Plan& p) { return p.cost.flights > 0; }

TEST(JointPlanner, EveryBundledScenarioPlansAndVerifies) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TENSEGRONE_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario sc = io::readScenarioFile(entry.path().string());
    const auto out = planScenario(sc);
    ASSERT_TRUE(out.solved()) << out.reason;
    EXPECT_EQ(violations(sc, out.plan), "");
    ++count;
  }
  EXPECT_GE(count, 6);
}

TEST(JointPlanner, PlateauNeedsAFlightGroundOnlyHasNone) {
  const auto plateau = planScenario(io::readScenarioFile(scenarioPath("plateau")));
  ASSERT_TRUE(plateau.solved()) << plateau.reason;
  EXPECT_TRUE(flies(plateau.plan));
  const auto ground = planScenario(io::readScenarioFile(scenarioPath("ground_only")));
  ASSERT_TRUE(ground.solved()) << ground.reason;
  EXPECT_FALSE(flies(ground.plan));
  EXPECT_GT(ground.plan.cost.rolls, 0);
}

TEST(JointPlanner, AerialOnlyRobotNeverRolls) {
  const auto out = planScenario(io::readScenarioFile(scenarioPath("air_only")));
  ASSERT_TRUE(out.solved()) << out.reason;
  EXPECT_EQ(out.plan.cost.rolls, 0);
  EXPECT_GT(out.plan.cost.flights, 0);
}

TEST(JointPlanner, Fig9JointPlanIsCheaperThanRollingOnlyWhenFlyingPays) {
  Scenario sc = io::readScenarioFile(scenarioPath("paper_fig9"));
  sc.robot.energy.fly_per_m = 0.5;  // flying pays
  sc.robot.energy.takeoff = 1.0;
  sc.robot.energy.landing = 1.0;
  const auto joint = planScenario(sc);
  ASSERT_TRUE(joint.solved()) << joint.reason;
  Scenario roll_only = sc;
  roll_only.robot.can_fly = false;
  const auto rolling = planScenario(roll_only);
  ASSERT_TRUE(rolling.solved()) << rolling.reason;
  EXPECT_FALSE(flies(rolling.plan));
  EXPECT_LT(joint.plan.cost.energy, rolling.plan.cost.energy);
  EXPECT_EQ(violations(sc, joint.plan), "");
}

TEST(JointPlanner, SameSeedSamePlanBytes) {
  const Scenario sc = io::readScenarioFile(scenarioPath("default"));
  const auto a = planScenario(sc), b = planScenario(sc);
  ASSERT_TRUE(a.solved()) << a.reason;
  EXPECT_EQ(withoutTimings(a.plan), withoutTimings(b.plan));
  EXPECT_EQ(a.plan.stopped_by, StopReason::kBudget);
}

// The roadmap's max_time_s is a wall-clock limit: a roadmap it cut short makes the run a
// "deadline" one (not byte-reproducible), and without a guide path the reason names that budget.
TEST(JointPlanner, TheRoadmapsOwnTimeBudgetIsReportedAsADeadline) {
  Scenario sc = io::readScenarioFile(scenarioPath("default"));
  sc.planner.roadmap.max_time_s = 1e-9;  // expired at the first draw
  const auto out = planScenario(sc);
  EXPECT_EQ(out.roadmap.stopped_by, StopReason::kDeadline);
  EXPECT_FALSE(out.solved());
  EXPECT_EQ(out.status, PlannerStatus::kTimeout);
  EXPECT_EQ(out.plan.stopped_by, StopReason::kDeadline);
  EXPECT_NE(out.reason.find("planner.roadmap.max_time_s"), std::string::npos) << out.reason;
}

TEST(JointPlanner, WallAroundTheStartIsNoPlanWithAReason) {
  Scenario sc = io::readScenarioFile(scenarioPath("ground_only"));
  // A closed ring of tall boxes around the start; this robot cannot fly.
  const Vec2 s = sc.start.position;
  for (int k = 0; k < 4; ++k) {
    Obstacle wall;
    wall.type = ShapeType::kBox;
    const bool horizontal = k < 2;
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    wall.center =
        Vec3(s.x() + (horizontal ? 0.0 : sign * 1.5), s.y() + (horizontal ? sign * 1.5 : 0.0), 1.0);
    wall.size = horizontal ? Vec3(3.3, 0.2, 2.0) : Vec3(0.2, 3.3, 2.0);
    sc.world.obstacles.push_back(wall);
  }
  const auto out = planScenario(sc);
  EXPECT_FALSE(out.solved());
  EXPECT_EQ(out.status, PlannerStatus::kNoSolution);
  EXPECT_FALSE(out.reason.empty());
}

int countOf(const std::vector<std::string>& lines, const std::string& text) {
  int n = 0;
  for (const auto& l : lines) n += l.find(text) != std::string::npos;
  return n;
}

/// The index N of the last "guide path N (...): plan with energy E, the best so far" line.
int bestGuideIndex(const std::vector<std::string>& attempts) {
  int best = -1;
  for (const auto& l : attempts)
    if (l.find("the best so far") != std::string::npos) best = std::stoi(l.substr(11));
  return best;
}

// Anytime: on forest seed 36 the first guide path that can be followed gives a dearer plan than a
// later one (found by `tensegrone bench forest --improve 0` against `--improve 3`). The energies
// are the plan's own, checked by the verifier ("costs add up").
TEST(JointPlanner, AnytimeKeepsTheCheaperPlanOfALaterGuidePath) {
  Scenario sc = generate::generateScenario("forest", 36).scenario;
  sc.planner.improve_attempts = 0;
  const auto first = planScenario(sc);
  sc.planner.improve_attempts = 3;
  const auto best = planScenario(sc);
  ASSERT_TRUE(first.solved()) << first.reason;
  ASSERT_TRUE(best.solved()) << best.reason;
  EXPECT_EQ(violations(sc, first.plan), "");
  EXPECT_EQ(violations(sc, best.plan), "");
  EXPECT_LT(best.plan.cost.energy, first.plan.cost.energy - 1e-6);
  // A later guide path (cost order; two graphs may give paths of equal cost).
  EXPECT_GT(bestGuideIndex(best.plan.attempts), bestGuideIndex(first.plan.attempts));
  EXPECT_GE(best.plan.guide.cost, first.plan.guide.cost);
  EXPECT_LT(best.plan.guide.cost, first.plan.cost.energy);  // the rule let it be tried
  EXPECT_EQ(countOf(first.plan.attempts, "plan with energy"), 1);
  EXPECT_GE(countOf(best.plan.attempts, "the best so far"), 2);
  EXPECT_EQ(best.plan.stopped_by, StopReason::kBudget);
  EXPECT_EQ(best.plan.attempts.back().rfind("stopped before guide path", 0), 0u)
      << best.plan.attempts.back();
  EXPECT_EQ(withoutTimings(best.plan), withoutTimings(planScenario(sc).plan));  // deterministic
}

// improve_attempts bounds the guide paths tried after the first plan.
TEST(JointPlanner, AnytimeTriesAtMostImproveAttemptsFurtherGuidePaths) {
  Scenario sc = generate::generateScenario("forest", 36).scenario;
  for (int n : {0, 1, 2}) {
    sc.planner.improve_attempts = n;
    const auto out = planScenario(sc);
    ASSERT_TRUE(out.solved()) << out.reason;
    const auto& a = out.plan.attempts;
    std::size_t first = 0;
    while (first < a.size() && a[first].find("plan with energy") == std::string::npos) ++first;
    ASSERT_LT(first, a.size());
    int tried = 0;
    for (std::size_t i = first + 1; i < a.size(); ++i) tried += a[i].rfind("guide path ", 0) == 0;
    EXPECT_LE(tried, n) << "improve_attempts " << n;
  }
}

}  // namespace
}  // namespace tensegrone
