#include "tensegrone/io/scenario_yaml.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario_compare.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/sha256.hpp"

namespace tensegrone::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> filesIn(const std::string& dir, const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(TENSEGRONE_SOURCE_DIR) / dir)) {
    if (e.path().extension() == ext) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string faultsOf(const std::string& text, const std::string& label = "t.yaml") {
  try {
    parseScenario(text, label);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal =
    "format: tensegrone-scenario/1\nname: m\nworld:\n  bounds: {min: [0, 0, 0], max: [10, 10, 4]}\n"
    "start: {position: [1, 1]}\ngoal: {position: [8, 8]}\n";

TEST(ScenarioYaml, ReadsEveryField) {
  const Scenario s =
      readScenarioFile(std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/good/all_fields.yaml");
  EXPECT_EQ(s.name, "all-fields_1.0");
  ASSERT_EQ(s.world.obstacles.size(), 5u);
  EXPECT_EQ(s.world.obstacles[0].type, ShapeType::kBox);
  EXPECT_DOUBLE_EQ(s.world.obstacles[0].yaw_deg, 30.0);
  EXPECT_TRUE(s.world.obstacles[0].top_rollable);
  EXPECT_EQ(s.world.obstacles[1].center, Vec3(20, 20, 0));
  EXPECT_DOUBLE_EQ(s.world.obstacles[1].z_max, 2.5);
  EXPECT_EQ(s.world.obstacles[2].polygon.size(), 5u);
  EXPECT_FALSE(s.world.obstacles[3].top_rollable);
  EXPECT_FALSE(s.world.obstacles[4].top_rollable);
  EXPECT_EQ(s.world.obstacles[4].polygon[3], Vec2(4, 22));
  ASSERT_EQ(s.robot.tensegrity.takeoff_faces.size(), 2u);
  EXPECT_EQ(s.robot.tensegrity.takeoff_faces[1], (FaceNodes{11, 9, 7}));
  EXPECT_EQ(s.goal.on, 2);
  EXPECT_EQ(s.goal.face_requirement, FaceRequirement::kTakeoff);
  EXPECT_EQ(s.planner.seed, 18446744073709551615ull);
  EXPECT_DOUBLE_EQ(s.planner.time_limit_s, 2.5);
  EXPECT_EQ(s.planner.improve_attempts, 5);
  EXPECT_EQ(s.planner.roadmap.max_samples, 800);
  EXPECT_EQ(s.planner.roadmap.k_paths, RoadmapSettings{}.k_paths);  // default kept
  EXPECT_EQ(s.planner.rolling.planner, RollingMethod::kReference);
  EXPECT_EQ(s.planner.aerial.collision, CollisionMethod::kGuided);
  EXPECT_DOUBLE_EQ(s.planner.aerial.resolution, 0.15);
  EXPECT_DOUBLE_EQ(s.robot.energy.max_roll_s, 1800.0);
}

TEST(ScenarioYaml, FillsSourceHashAndBaseDir) {
  const std::string path = std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/good/all_fields.yaml";
  const Scenario s = readScenarioFile(path);
  EXPECT_EQ(s.sha256, sha256Hex(slurp(path)));
  EXPECT_EQ(s.base_dir, std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/good");
  EXPECT_EQ(s.source.file, path);
  // Line 8 is the box; its size[1] is at column 51 (1-based).
  EXPECT_EQ(s.source.find("world.obstacles[0].size[1]"), std::make_pair(8, 51));
  EXPECT_EQ(s.source.find("world.obstacles[0]"), std::make_pair(8, 7));
  EXPECT_EQ(s.source.find("world.obstacles[4].polygon[3][0]"), std::make_pair(17, 12));
  EXPECT_EQ(s.source.find("planner.rolling.delta_s"), std::make_pair(38, 42));
}

TEST(ScenarioYaml, DefaultsWhenOmitted) {
  const Scenario s = parseScenario(kMinimal, "m.yaml");
  Scenario d;
  d.name = "m";
  d.world.bounds = Aabb{Vec3(0, 0, 0), Vec3(10, 10, 4)};
  d.start.position = Vec2(1, 1);
  d.goal.position = Vec3(8, 8, 0);
  EXPECT_EQ(testing::fieldDump(s), testing::fieldDump(d));
}

TEST(ScenarioYaml, RoundTripsEveryGoodFileAndBundledScenario) {
  std::vector<fs::path> files = filesIn("tests/data/good", ".yaml");
  for (const auto& p : filesIn("scenarios", ".yaml")) files.push_back(p);
  ASSERT_GE(files.size(), 4u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const Scenario a = readScenarioFile(path.string());
    const std::string written = writeScenario(a);
    const Scenario b = parseScenario(written, "written.yaml", a.base_dir);
    EXPECT_EQ(testing::fieldDump(a), testing::fieldDump(b));
    EXPECT_EQ(writeScenario(b), written);
  }
}

// robot.sensing.range_m (docs/scenario.md): read strictly, 0 (the executive's default) when absent,
// written back only when given.
TEST(ScenarioYaml, SensingRange) {
  EXPECT_EQ(parseScenario(kMinimal, "m.yaml").robot.sensing.range_m, 0.0);
  const std::string given = std::string(kMinimal) + "robot:\n  sensing: {range_m: 2.5}\n";
  const Scenario s = parseScenario(given, "m.yaml");
  EXPECT_DOUBLE_EQ(s.robot.sensing.range_m, 2.5);
  const std::string written = writeScenario(s);
  EXPECT_NE(written.find("sensing: {range_m: 2.5}"), std::string::npos) << written;
  EXPECT_DOUBLE_EQ(parseScenario(written, "w.yaml").robot.sensing.range_m, 2.5);
  EXPECT_EQ(writeScenario(parseScenario(kMinimal, "m.yaml")).find("sensing"), std::string::npos);
  const std::string negative = std::string(kMinimal) + "robot:\n  sensing: {range_m: -1}\n";
  EXPECT_NE(faultsOf(negative).find("t.yaml:8:22: robot.sensing.range_m"), std::string::npos)
      << faultsOf(negative);
  const std::string unknown = std::string(kMinimal) + "robot:\n  sensing: {range: 2}\n";
  EXPECT_NE(faultsOf(unknown).find("robot.sensing.range"), std::string::npos) << faultsOf(unknown);
}

TEST(ScenarioYaml, WriterKeepsAwkwardNumbersExactly) {
  Scenario s = parseScenario(kMinimal, "m.yaml");
  s.start.yaw_deg = 0.1 + 0.2;
  s.robot.aerial.max_vel = 1e-7;
  s.world.bounds.max.x() = 12345.678901234567;
  s.robot.tensegrity.primitives = "geometric";
  const Scenario b = parseScenario(writeScenario(s), "w.yaml");
  EXPECT_EQ(b.start.yaw_deg, 0.1 + 0.2);
  EXPECT_EQ(b.robot.aerial.max_vel, 1e-7);
  EXPECT_EQ(b.world.bounds.max.x(), 12345.678901234567);
}

TEST(ScenarioYaml, QuotedNumberIsAString) {
  std::string t = kMinimal;
  t.replace(t.find("[1, 1]"), 6, "[1, \"1\"]");
  EXPECT_EQ(faultsOf(t), "t.yaml:5:23: start.position[1]: expected a number, got the string \"1\"");
}

TEST(ScenarioYaml, CollectsAllFaultsInFileOrder) {
  std::string t = kMinimal;
  t.replace(t.find("[8, 8]"), 6, "[8, 80]");
  t.replace(t.find("max: [10, 10, 4]"), 16, "max: [10, 10, -4]");
  t += "extra: 1\n";
  EXPECT_EQ(faultsOf(t),
            "t.yaml:4:42: world.bounds.max[2]: must be > min[2] (0), got -4\n"
            "t.yaml:7:1: extra: unknown key 'extra'");
  // A goal outside the bounds is a rule between sections: verify::checkScenario's, not io's.
  t.replace(t.find("max: [10, 10, -4]"), 17, "max: [10, 10, 4]");
  EXPECT_EQ(faultsOf(t), "t.yaml:7:1: extra: unknown key 'extra'");
}

TEST(ScenarioYaml, RefusesFilesOver16MiB) {
  const fs::path p =
      fs::temp_directory_path() / ("tensegrone_big_" + std::to_string(getpid()) + ".yaml");
  {
    std::ofstream out(p, std::ios::binary);
    out << kMinimal << "#";
    out << std::string(kMaxScenarioBytes, ' ') << "\n";
  }
  try {
    readScenarioFile(p.string());
    ADD_FAILURE() << "a file over 16 MiB was read";
  } catch (const InputError& e) {
    ASSERT_EQ(e.faults().size(), 1u);
    EXPECT_NE(e.faults()[0].message.find("larger than 16 MiB"), std::string::npos);
  }
  fs::remove(p);
}

TEST(ScenarioYaml, MissingFileIsInputError) {
  EXPECT_THROW(readScenarioFile("/nonexistent/x.yaml"), InputError);
}

TEST(ScenarioYaml, DeepNestingIsRefusedWithoutRecursion) {
  std::string t = kMinimal;
  t += "planner: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  const std::string f = faultsOf(t);
  EXPECT_NE(f.find("nested deeper than 32 levels"), std::string::npos) << f.substr(0, 300);
}

}  // namespace
}  // namespace tensegrone::io
