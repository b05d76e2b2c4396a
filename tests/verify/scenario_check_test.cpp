// verify::checkScenario, the one place for a scenario's rules of meaning: the same faults for a
// file (with its FILE:LINE:COL) as for a Scenario built in code (with the field path alone).
#include "tensegrone/verify/scenario_check.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"

namespace tensegrone::verify {
namespace {

namespace fs = std::filesystem;

std::string text(const std::vector<Fault>& faults) {
  std::string s;
  for (const Fault& f : faults) s += f.str() + "\n";
  return s;
}

/// What `tensegrone validate` prints: io's faults, else checkScenario's.
std::string faultsOfFile(const std::string& path) {
  try {
    return text(checkScenario(io::readScenarioFile(path)));
  } catch (const InputError& e) {
    return text(e.faults());
  }
}

// Each tests/data/bad/NAME.yaml gives exactly the lines of NAME.expected.
TEST(ScenarioCheck, EveryBadFileGivesItsMessages) {
  ASSERT_EQ(chdir(TENSEGRONE_SOURCE_DIR), 0);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator("tests/data/bad")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 50u);
  for (const fs::path& p : files) {
    const std::string name = p.stem().string();
    const std::string rel = "tests/data/bad/" + name + ".yaml";
    SCOPED_TRACE(rel);
    std::ifstream in("tests/data/bad/" + name + ".expected");
    ASSERT_TRUE(in.good()) << "missing " << name << ".expected";
    std::stringstream expected;
    expected << in.rdbuf();
    std::string want = expected.str();
    while (!want.empty() && want.back() == '\n') want.pop_back();
    std::string got = faultsOfFile(rel);
    while (!got.empty() && got.back() == '\n') got.pop_back();
    EXPECT_EQ(got, want);
  }
}

Scenario sound() {
  Scenario s;
  s.name = "code";
  s.world.bounds = Aabb{Vec3(0, 0, 0), Vec3(20, 20, 6)};
  Obstacle prism;
  prism.type = ShapeType::kPrism;
  prism.polygon = {Vec2(10, 10), Vec2(12, 10), Vec2(12, 12), Vec2(10, 12)};
  prism.z_min = 0;
  prism.z_max = 2;
  s.world.obstacles.push_back(prism);
  s.start.position = Vec2(2, 2);
  s.goal.position = Vec3(18, 18, 0);
  return s;
}

TEST(ScenarioCheck, AScenarioBuiltInCodeIsCheckedWithoutWritingYaml) {
  EXPECT_EQ(text(checkScenario(sound())), "");
  EXPECT_NO_THROW(requireValidScenario(sound()));
  Scenario s = sound();
  s.start.face = {0, 1, 2};
  s.world.obstacles[0].polygon = {Vec2(10, 10), Vec2(12, 12), Vec2(12, 10), Vec2(10, 12)};
  Obstacle far = sound().world.obstacles[0];
  for (Vec2& v : far.polygon) v.x() += 30;
  s.world.obstacles.push_back(far);
  EXPECT_EQ(text(checkScenario(s)),
            "start.face: [0, 1, 2] is not a face of the robot's hull\n"
            "world.obstacles[0].polygon: self-intersecting polygon: edges 0 and 2 meet\n"
            "world.obstacles[1]: lies wholly outside world.bounds\n");
  EXPECT_THROW(requireValidScenario(s), InputError);
  // Once the shapes are sound, the geometric rules: a start inside an obstacle.
  Scenario inside = sound();
  inside.start.position = Vec2(11, 11);
  const std::string got = text(checkScenario(inside));
  EXPECT_NE(got.find("start: the resting body collides with an obstacle"), std::string::npos)
      << got;
}

// The rules between fields and sections (once io's): built in code, each names its field path;
// they come first, alone, as the world and the poses read the fields they relate.
TEST(ScenarioCheck, RulesBetweenSectionsNameTheirFieldsInCode) {
  Scenario s = sound();
  s.start.on = 0;            // a prism: no rollable top
  s.goal.on = 3;             // the world has one obstacle
  s.start.face = {0, 1, 2};  // a shape fault, not reported while these stand
  EXPECT_EQ(text(checkScenario(s)),
            "start.on: obstacle 0 (prism) has no rollable top\n"
            "goal.on: names obstacle 3, but the world has 1 obstacles\n");
  EXPECT_EQ(text(checkShapes(s)), text(checkScenario(s)));  // the CLI's first check has them too

  Scenario out = sound();
  out.start.position = Vec2(-1, 2);
  out.goal.on = kAir;
  out.goal.position = Vec3(18, 18, 7);  // above the 6 m bounds
  out.robot.can_fly = false;
  EXPECT_EQ(text(checkScenario(out)),
            "start.position: lies outside world.bounds\n"
            "goal.position: lies outside world.bounds\n"
            "goal.on: on: air needs a robot that can fly, but modes has no fly\n");
  out.goal.on = kGround;  // a surface goal's z is not checked, a hover goal's is
  out.goal.position.z() = 70;
  out.start.position = Vec2(2, 2);
  EXPECT_EQ(text(checkScenario(out)), "");

  Scenario flying = sound();
  flying.robot.can_fly = true;
  flying.robot.tensegrity.takeoff_faces.clear();
  EXPECT_EQ(text(checkScenario(flying)),
            "robot.tensegrity.takeoff_faces: must not be empty while the robot can fly (modes has "
            "fly)\n");
  flying.robot.tensegrity.thrust_axis = Vec3(0, 0, -1);
  flying.robot.tensegrity.max_takeoff_tilt_deg = 90;
  EXPECT_EQ(text(checkScenario(flying)), "");
  flying.robot.tensegrity.takeoff_faces = {{0, 9, 10}};
  EXPECT_EQ(text(checkScenario(flying)),
            "robot.tensegrity.thrust_axis: give takeoff_faces or thrust_axis, not both\n");
}

// The same rules from a file keep io's FILE:LINE:COL: io hands the marks of the fields it read.
TEST(ScenarioCheck, RulesBetweenSectionsNameFileLineAndColumn) {
  const std::string base =
      "format: tensegrone-scenario/1\nname: x\n"
      "world:\n  bounds: {min: [0, 0, 0], max: [20, 20, 6]}\n"
      "  obstacles: [{type: cylinder, center: [4, 15], radius: 1, z: [0, 3]}]\n";
  const auto faults = [&](const std::string& rest) {
    return text(checkScenario(io::parseScenario(base + rest, "f.yaml")));
  };
  EXPECT_EQ(faults("start: {position: [4, 15], on: 0}\ngoal: {position: [18, 30]}\n"),
            "f.yaml:6:32: start.on: obstacle 0 (cylinder) has no rollable top\n"
            "f.yaml:7:18: goal.position: lies outside world.bounds\n");
  EXPECT_EQ(faults("start: {position: [2, 2]}\ngoal: {position: [18, 18], on: 1}\n"
                   "robot: {tensegrity: {takeoff_faces: [], thrust_axis: [0, 0, -1], "
                   "max_takeoff_tilt_deg: 20}}\n"),
            "f.yaml:7:32: goal.on: names obstacle 1, but the world has 1 obstacles\n"
            "f.yaml:8:54: robot.tensegrity.thrust_axis: give takeoff_faces or thrust_axis, not "
            "both\n");
}

TEST(ScenarioCheck, ALibraryFaultAgainstTheBodyNamesTheLibraryFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("tensegrone-check-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "lib.json") << R"({"format": "tensegrone-primitives/1", "rolls": [
  {"from": [0, 4, 8], "to": [7, 9, 11], "dx": 0, "dy": 0, "dyaw_deg": 0}]})";
  std::ofstream(dir / "s.yaml") << "format: tensegrone-scenario/1\nname: lib\n"
                                   "world: {bounds: {min: [0, 0, 0], max: [20, 20, 6]}}\n"
                                   "robot: {tensegrity: {primitives: lib.json}}\n"
                                   "start: {position: [2, 2]}\ngoal: {position: [18, 18]}\n";
  const std::string s = (dir / "s.yaml").string(), lib = (dir / "lib.json").string();
  EXPECT_EQ(faultsOfFile(s), s + ":4:34: robot.tensegrity.primitives: names a faulty primitive " +
                                 "library file: " + lib + "\n" + lib +
                                 ":2:3: rolls[0]: from and to are not adjacent faces\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tensegrone::verify
