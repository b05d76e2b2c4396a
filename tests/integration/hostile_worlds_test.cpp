// Hostile worlds: huge and tiny coordinates, thousands of overlapping obstacles,
// zero-volume shapes, start on the goal, an unreachable top, a wall around the start, bounds
// thinner than the robot. Each scenario is written as a file and taken the way `tensegrone plan`
// takes it (read, checked, planned under a time limit): it must give a plan that the independent
// verifier accepts, or bad input (exit 2) with a FILE:LINE:COLUMN: PATH: message, or no plan
// (exit 3) with a reason, and the planner must return within its time limit plus the documented
// margin (docs/guarantees.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
constexpr double kSlowdown = 4.0;  // CI runs these tests under ASan + UBSan, 3-5x slower
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
constexpr double kSlowdown = 4.0;
#else
constexpr double kSlowdown = 1.0;
#endif
#else
constexpr double kSlowdown = 1.0;
#endif

constexpr double kTimeLimitS = 1.5 * kSlowdown;
/// docs/guarantees.md: a run (world build, then planning) returns within its limit plus 0.35 s,
/// measured in Release over the suites; the tests allow 0.5 s for a loaded machine.
constexpr double kMarginS = 0.5 * kSlowdown;

/// What `tensegrone plan` would do with the file: its exit code and its message.
struct Outcome {
  int code = -1;
  std::string message;  ///< the faults (exit 2) or the reason (exit 3)
  double plan_s = 0.0;  ///< wall time from building the world to the planner's return
};

std::string scenarioText(const std::string& bounds, const std::string& obstacles,
                         const std::string& rest) {
  std::string s =
      "format: tensegrone-scenario/1\nname: hostile\nworld:\n  bounds: " + bounds + "\n";
  s += obstacles.empty() ? "  obstacles: []\n" : "  obstacles:\n" + obstacles;
  return s + rest + "planner: {seed: 1}\n";
}

std::string obstacleLine(const std::string& body) { return "    - {" + body + "}\n"; }

struct HostileWorlds : ::testing::Test {
  fs::path dir =
      fs::temp_directory_path() / ("tensegrone-hostile-" + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::string file;
  Outcome plan;

  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  /// Reads, checks and plans `yaml` under the time limit; a plan must pass the verifier.
  void planText(const std::string& yaml) {
    file = (dir / "s.yaml").string();
    std::ofstream(file) << yaml;
    plan = Outcome{};
    try {
      Scenario sc = io::readScenarioFile(file);
      std::vector<Fault> faults = verify::checkScenario(sc, world::World(sc.world));
      if (!faults.empty()) throw InputError(std::move(faults));
      planChecked(sc);
    } catch (const InputError& e) {
      plan.code = 2;
      for (const Fault& f : e.faults()) plan.message += f.str() + "\n";
      if (e.faults().empty()) plan.message = e.what();
      expectFault("[^:]+");
    }
    std::cout << "[ outcome  ] exit " << plan.code << " after " << plan.plan_s
              << " s: " << plan.message.substr(0, plan.message.find('\n')) << '\n';
  }

  void planChecked(const Scenario& sc) {
    const Stopwatch watch;
    const planner::JointPlanner jp(sc);
    const planner::PlanOutcome out = jp.plan(Termination::afterSeconds(kTimeLimitS));
    plan.plan_s = watch.ms() / 1e3;
    EXPECT_LE(plan.plan_s, kTimeLimitS + kMarginS) << out.reason;
    plan.code = out.solved() ? 0 : 3;
    plan.message = out.solved() ? "plan verifies" : out.reason;
    if (out.solved()) {
      for (const auto& v : verify::verifyPlan(sc, jp.world(), out.plan))
        ADD_FAILURE() << "the plan fails the verifier: " << v.str();
    } else {
      EXPECT_FALSE(out.reason.empty());
    }
  }

  /// Exit 2 with a `FILE:LINE:COLUMN: PATH: message` line whose path matches `path_regex`.
  void expectFault(const std::string& path_regex) const {
    EXPECT_EQ(plan.code, 2) << plan.message;
    const std::regex line(std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                          ":[0-9]+:[0-9]+: " + path_regex + ": .+");
    std::istringstream in(plan.message);
    bool found = false;
    for (std::string l; std::getline(in, l);) found = found || std::regex_match(l, line);
    EXPECT_TRUE(found) << "no fault at " << path_regex << " in:\n" << plan.message;
  }
};

const std::string kGroundStartGoal =
    "start: {position: [2, 2], on: ground, face: [0, 4, 8]}\n"
    "goal: {position: [18, 18], on: ground}\n";

TEST_F(HostileWorlds, WorldOffsetByAMillionMetresIsRefusedWithItsPlace) {
  planText(scenarioText("{min: [1000000, 1000000, 0], max: [1000020, 1000020, 6]}",
                        obstacleLine("type: box, center: [1000010, 1000010, 1], size: [4, 4, 2]"),
                        "start: {position: [1000002, 1000002], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [1000018, 1000018], on: ground}\n"));
  expectFault(R"(world\.bounds\.min\[0\])");
}

TEST_F(HostileWorlds, WorldAtTheCoordinateLimitPlans) {
  // 99 980 m from the origin: the largest offset the reader accepts, with a detour around a box.
  planText(scenarioText("{min: [99975, 99975, 0], max: [99995, 99995, 6]}",
                        obstacleLine("type: box, center: [99985, 99985, 1], size: [4, 4, 2]"),
                        "start: {position: [99977, 99977], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [99993, 99993], on: ground}\n"));
  EXPECT_EQ(plan.code, 0) << plan.message;
}

TEST_F(HostileWorlds, TenKilometreWideWorld) {
  std::string obstacles;
  for (int k = 1; k < 10; ++k)
    obstacles += obstacleLine("type: cylinder, center: [" + std::to_string(1000 * k) + ", " +
                              std::to_string(1000 * k + 3) + "], radius: 20, z: [0, 30]");
  planText(scenarioText("{min: [0, 0, 0], max: [10000, 10000, 50]}", obstacles,
                        "start: {position: [5, 5], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [9995, 9995], on: ground}\n"));
  // A plan that verifies, or no plan with a reason (the time limit, or a roadmap that spent its
  // sample cap without joining start and goal: which one depends on the machine's speed).
  EXPECT_TRUE(plan.code == 0 || plan.code == 3) << plan.message;
}

TEST_F(HostileWorlds, MillimetreObstacles) {
  // A field of 1 mm cubes and pins: each one still blocks the body (the shapes are exact).
  std::string obstacles;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const std::string x = std::to_string(6 + 0.8 * i), y = std::to_string(6 + 0.8 * j);
      obstacles += (i + j) % 2 == 0 ? obstacleLine("type: box, center: [" + x + ", " + y +
                                                   ", 0.0005], size: [0.001, 0.001, 0.001]")
                                    : obstacleLine("type: cylinder, center: [" + x + ", " + y +
                                                   "], radius: 0.0005, z: [0, 0.002]");
    }
  planText(scenarioText("{min: [0, 0, 0], max: [20, 20, 6]}", obstacles, kGroundStartGoal));
  EXPECT_EQ(plan.code, 0) << plan.message;
}

TEST_F(HostileWorlds, WorldOfAFewRobotDiameters) {
  planText(scenarioText("{min: [0, 0, 0], max: [3, 3, 2]}", "",
                        "start: {position: [0.7, 0.7], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [2.3, 2.3], on: ground}\n"));
  EXPECT_EQ(plan.code, 0) << plan.message;
}

TEST_F(HostileWorlds, ThreeThousandOverlappingObstacles) {
  // A pile of boxes and cylinders on one another around (10, 10), between the start and the goal.
  std::string obstacles;
  for (int k = 0; k < 3000; ++k) {
    const double a = 0.61803398875 * k, r = 2.0 * (k % 97) / 97.0;
    const std::string x = std::to_string(10 + r * std::cos(6.2831853 * a)),
                      y = std::to_string(10 + r * std::sin(6.2831853 * a));
    const std::string z0 = std::to_string(0.01 * (k % 200)),
                      z1 = std::to_string(0.01 * (k % 200) + 1);
    obstacles += k % 2 == 0
                     ? obstacleLine("type: box, center: [" + x + ", " + y + ", " +
                                    std::to_string(0.01 * (k % 200) + 0.5) +
                                    "], size: [1, 0.6, 1], yaw_deg: " + std::to_string(k % 90))
                     : obstacleLine("type: cylinder, center: [" + x + ", " + y +
                                    "], radius: 0.4, z: [" + z0 + ", " + z1 + "]");
  }
  planText(scenarioText("{min: [0, 0, 0], max: [20, 20, 6]}", obstacles, kGroundStartGoal));
  EXPECT_EQ(plan.code, 0) << plan.message;
}

struct ZeroVolume {
  const char* shape;  ///< the second obstacle's YAML
  const char* path;   ///< the field the fault must name
};

TEST_F(HostileWorlds, ZeroVolumeShapesAreRefusedWithTheirPlace) {
  const ZeroVolume cases[] = {
      {"type: box, center: [10, 4, 1], size: [2, 2, 0]", R"(world\.obstacles\[1\]\.size\[2\])"},
      {"type: box, center: [10, 4, 1], size: [0, 2, 2]", R"(world\.obstacles\[1\]\.size\[0\])"},
      {"type: cylinder, center: [10, 4], radius: 0, z: [0, 2]", R"(world\.obstacles\[1\]\.radius)"},
      {"type: cylinder, center: [10, 4], radius: 1, z: [1, 1]", R"(world\.obstacles\[1\]\.z\[1\])"},
      {"type: sphere, center: [10, 4, 2], radius: 0", R"(world\.obstacles\[1\]\.radius)"},
      {"type: prism, polygon: [[9, 3], [11, 3], [13, 3]], z: [0, 2]",
       R"(world\.obstacles\[1\]\.polygon)"},
      {"type: prism, polygon: [[9, 3], [11, 3], [11, 5]], z: [2, 2]",
       R"(world\.obstacles\[1\]\.z\[1\])"},
      {"type: prism, polygon: [[9, 3], [11, 3], [11, 3], [9, 3]], z: [0, 2]",
       R"(world\.obstacles\[1\]\.polygon.*)"},
  };
  for (const ZeroVolume& c : cases) {
    SCOPED_TRACE(c.shape);
    planText(scenarioText(
        "{min: [0, 0, 0], max: [20, 20, 6]}",
        obstacleLine("type: box, center: [10, 10, 1], size: [4, 4, 2]") + obstacleLine(c.shape),
        kGroundStartGoal));
    expectFault(c.path);
  }
}

TEST_F(HostileWorlds, StartAndGoalOnTheSameSpot) {
  planText(scenarioText("{min: [0, 0, 0], max: [20, 20, 6]}",
                        obstacleLine("type: box, center: [10, 10, 1], size: [4, 4, 2]"),
                        "start: {position: [2, 2], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [2, 2], on: ground}\n"));
  EXPECT_EQ(plan.code, 0) << plan.message;
}

TEST_F(HostileWorlds, GoalOnATopARollingOnlyRobotCannotReach) {
  planText(
      scenarioText("{min: [0, 0, 0], max: [20, 20, 6]}",
                   obstacleLine("type: box, center: [10, 10, 1], size: [4, 4, 2], top: rollable"),
                   "robot: {tensegrity: {takeoff_faces: []}, modes: [roll]}\n"
                   "start: {position: [2, 2], on: ground, face: [0, 4, 8]}\n"
                   "goal: {position: [10, 10], on: 0}\n"));
  EXPECT_EQ(plan.code, 3) << plan.message;
  EXPECT_NE(plan.message.find("surface 0"), std::string::npos) << plan.message;
  EXPECT_NE(plan.message.find("cannot fly"), std::string::npos) << plan.message;
}

/// A ring of 2 m walls around (x, y), and a roof on it when asked.
std::string ringAround(double x, double y, bool roof) {
  const auto at = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  const std::string X = at(x), Y = at(y), Xm = at(x - 1.5), Xp = at(x + 1.5), Ym = at(y - 1.5),
                    Yp = at(y + 1.5);
  std::string obstacles;
  for (const std::string& w : {"[" + X + ", " + Ym + ", 1], size: [3.3, 0.2, 2]",
                               "[" + X + ", " + Yp + ", 1], size: [3.3, 0.2, 2]",
                               "[" + Xm + ", " + Y + ", 1], size: [0.2, 3.3, 2]",
                               "[" + Xp + ", " + Y + ", 1], size: [0.2, 3.3, 2]"})
    obstacles += obstacleLine("type: box, center: " + w);
  if (roof)
    obstacles +=
        obstacleLine("type: box, center: [" + X + ", " + Y + ", 2.1], size: [3.3, 3.3, 0.2]");
  return obstacles;
}

std::string ringAroundTheStart(bool roof) {
  return scenarioText("{min: [0, 0, 0], max: [20, 20, 6]}", ringAround(5, 5, roof),
                      "start: {position: [5, 5], on: ground, face: [0, 4, 8]}\n"
                      "goal: {position: [18, 18], on: ground}\n");
}

TEST_F(HostileWorlds, WallAroundTheStartOfAFlyingRobotIsHoppedOver) {
  planText(ringAroundTheStart(false));
  EXPECT_EQ(plan.code, 0) << plan.message;
}

// The enclosed side is named: the start here, the goal below.
TEST_F(HostileWorlds, WallAndRoofAroundTheStartIsNoPlanWithAReason) {
  planText(ringAroundTheStart(true));
  EXPECT_EQ(plan.code, 3) << plan.message;
  EXPECT_EQ(plan.message.rfind("start enclosed on the ground", 0), 0u) << plan.message;
}

TEST_F(HostileWorlds, WallAndRoofAroundTheGoalIsNoPlanNamingTheGoal) {
  planText(scenarioText("{min: [0, 0, 0], max: [20, 20, 6]}", ringAround(15, 15, true),
                        "start: {position: [2, 2], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [15, 15], on: ground}\n"));
  EXPECT_EQ(plan.code, 3) << plan.message;
  EXPECT_EQ(plan.message.rfind("goal enclosed on the ground", 0), 0u) << plan.message;
}

TEST_F(HostileWorlds, BoundsLowerThanTheRobotAreRefused) {
  planText(scenarioText("{min: [0, 0, 0], max: [20, 20, 0.3]}", "", kGroundStartGoal));
  expectFault(R"(start\.position)");
}

TEST_F(HostileWorlds, BoundsNarrowerThanTheRobotAreRefused) {
  planText(scenarioText("{min: [0, 1.8, 0], max: [20, 2.2, 6]}", "",
                        "start: {position: [2, 2], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [18, 2], on: ground}\n"));
  expectFault(R"(start\.position)");
}

}  // namespace
}  // namespace tensegrone
