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
