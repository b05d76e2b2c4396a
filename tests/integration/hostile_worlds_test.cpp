// Hostile worlds (issue 8 item 2): huge and tiny coordinates, thousands of overlapping obstacles,
// zero-volume shapes, start on the goal, an unreachable top, a wall around the start, bounds
// thinner than the robot. Each scenario goes through the CLI as a user would run it: it must give a
// plan that the independent verifier accepts, or exit 2 (with FILE:LINE:COLUMN: PATH: message) or 3
// (with a reason), within its time limit plus the documented margin (docs/guarantees.md).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

constexpr double kTimeLimitS = 1.5;
/// docs/guarantees.md documents the margin of a Release build; the tests also run under ASan and
/// UBSan (3-5x slower reading, checking and world building, which the deadline does not cover), so
/// the bound asserted here is that margin with room for the sanitizers and process start-up.
constexpr double kAssertedMarginS = 2.0;

struct CliRun {
  int code = -1;
  std::string output;  ///< stdout and stderr together
  double wall_s = 0.0;
};

CliRun cli(const std::string& args) {
  const std::string cmd = std::string(TENSEGRONE_CLI) + " " + args + " 2>&1";
  CliRun r;
  const auto t0 = std::chrono::steady_clock::now();
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = p ? pclose(p) : -1;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// The YAML text of a scenario: bounds, obstacle lines, and the rest (robot, start, goal).
std::string scenarioText(const std::string& bounds, const std::string& obstacles,
                         const std::string& rest) {
  std::string s =
      "format: tensegrone-scenario/1\nname: hostile\nworld:\n  bounds: " + bounds + "\n";
  s += obstacles.empty() ? "  obstacles: []\n" : "  obstacles:\n" + obstacles;
  return s + rest + "planner: {seed: 1}\n";
}

std::string lastLine(const std::string& text) {
  const std::size_t end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end + 1 - (begin + 1));
}

std::string obstacleLine(const std::string& body) { return "    - {" + body + "}\n"; }

struct HostileWorlds : ::testing::Test {
  fs::path dir =
      fs::temp_directory_path() / ("tensegrone-hostile-" + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::string file;
  CliRun plan;

  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  /// Plans `yaml` under the time limit; a plan written must pass `tensegrone verify`.
  void planText(const std::string& yaml) {
    file = (dir / "s.yaml").string();
    std::ofstream(file) << yaml;
    const std::string out = (dir / "p.json").string();
    std::ostringstream limit;
    limit << kTimeLimitS;
    plan = cli("plan " + file + " -o " + out + " --time-limit " + limit.str());
    std::cout << "[ outcome  ] exit " << plan.code << " after " << plan.wall_s
              << " s: " << lastLine(plan.output) << '\n';
    EXPECT_LE(plan.wall_s, kTimeLimitS + kAssertedMarginS) << plan.output;
    EXPECT_TRUE(plan.code == 0 || plan.code == 2 || plan.code == 3) << plan.output;
    if (plan.code == 0) {
      const CliRun v = cli("verify " + file + " " + out);
      EXPECT_EQ(v.code, 0) << v.output;
    } else {
      EXPECT_FALSE(fs::exists(out));
    }
    if (plan.code == 3) {
      EXPECT_NE(plan.output.find("no plan: "), std::string::npos) << plan.output;
    }
    if (plan.code == 2) expectFault("[^:]+");
  }

  /// Exit 2 with a `FILE:LINE:COLUMN: PATH: message` line whose path matches `path_regex`.
  void expectFault(const std::string& path_regex) const {
    EXPECT_EQ(plan.code, 2) << plan.output;
    const std::regex line(std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                          ":[0-9]+:[0-9]+: " + path_regex + ": .+");
    std::istringstream in(plan.output);
    bool found = false;
    for (std::string l; std::getline(in, l);) found = found || std::regex_match(l, line);
    EXPECT_TRUE(found) << "no fault at " << path_regex << " in:\n" << plan.output;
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
  EXPECT_EQ(plan.code, 0) << plan.output;
}

TEST_F(HostileWorlds, TenKilometreWideWorld) {
  std::string obstacles;
  for (int k = 1; k < 10; ++k)
    obstacles += obstacleLine("type: cylinder, center: [" + std::to_string(1000 * k) + ", " +
                              std::to_string(1000 * k + 3) + "], radius: 20, z: [0, 30]");
  planText(scenarioText("{min: [0, 0, 0], max: [10000, 10000, 50]}", obstacles,
                        "start: {position: [5, 5], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [9995, 9995], on: ground}\n"));
  if (plan.code == 3) {
    EXPECT_NE(plan.output.find("time limit"), std::string::npos) << plan.output;
  }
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
  EXPECT_EQ(plan.code, 0) << plan.output;
}

TEST_F(HostileWorlds, WorldOfAFewRobotDiameters) {
  planText(scenarioText("{min: [0, 0, 0], max: [3, 3, 2]}", "",
                        "start: {position: [0.7, 0.7], on: ground, face: [0, 4, 8]}\n"
                        "goal: {position: [2.3, 2.3], on: ground}\n"));
  EXPECT_EQ(plan.code, 0) << plan.output;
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
  EXPECT_EQ(plan.code, 0) << plan.output;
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
  EXPECT_EQ(plan.code, 0) << plan.output;
}

TEST_F(HostileWorlds, GoalOnATopARollingOnlyRobotCannotReach) {
  planText(
      scenarioText("{min: [0, 0, 0], max: [20, 20, 6]}",
                   obstacleLine("type: box, center: [10, 10, 1], size: [4, 4, 2], top: rollable"),
                   "robot: {tensegrity: {takeoff_faces: []}, modes: [roll]}\n"
                   "start: {position: [2, 2], on: ground, face: [0, 4, 8]}\n"
                   "goal: {position: [10, 10], on: 0}\n"));
  EXPECT_EQ(plan.code, 3) << plan.output;
  EXPECT_NE(plan.output.find("surface 0"), std::string::npos) << plan.output;
  EXPECT_NE(plan.output.find("cannot fly"), std::string::npos) << plan.output;
}

/// A ring of 2 m walls around (5, 5), and a roof on it when asked.
std::string ringAroundTheStart(bool roof) {
  std::string obstacles;
  for (const char* w : {"[5, 3.5, 1], size: [3.3, 0.2, 2]", "[5, 6.5, 1], size: [3.3, 0.2, 2]",
                        "[3.5, 5, 1], size: [0.2, 3.3, 2]", "[6.5, 5, 1], size: [0.2, 3.3, 2]"})
    obstacles += obstacleLine(std::string("type: box, center: ") + w);
  if (roof) obstacles += obstacleLine("type: box, center: [5, 5, 2.1], size: [3.3, 3.3, 0.2]");
  return scenarioText("{min: [0, 0, 0], max: [20, 20, 6]}", obstacles,
                      "start: {position: [5, 5], on: ground, face: [0, 4, 8]}\n"
                      "goal: {position: [18, 18], on: ground}\n");
}

TEST_F(HostileWorlds, WallAroundTheStartOfAFlyingRobotIsHoppedOver) {
  planText(ringAroundTheStart(false));
  EXPECT_EQ(plan.code, 0) << plan.output;
}

TEST_F(HostileWorlds, WallAndRoofAroundTheStartIsNoPlanWithAReason) {
  planText(ringAroundTheStart(true));
  EXPECT_EQ(plan.code, 3) << plan.output;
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
