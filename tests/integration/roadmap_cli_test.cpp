// The `tensegrone roadmap` command, run as a process (TENSEGRONE_CLI).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

// Top view of the scenario: a wall W (1 m thick, 5 m high) across the whole map, S and G apart.
//   +-------+-+-------+
//   |  S    |W|    G  |
//   +-------+-+-------+
std::string wallScenario(const std::string& modes) {
  return "format: tensegrone-scenario/1\n"
         "name: wall-cli\n"
         "world:\n"
         "  bounds: {min: [0, 0, 0], max: [20, 10, 8]}\n"
         "  obstacles:\n"
         "    - {type: box, center: [10, 5, 2.5], size: [1, 10, 5]}\n"
         "robot:\n"
         "  modes: " +
         modes +
         "\n"
         "start: {position: [2, 5]}\n"
         "goal: {position: [18, 5]}\n"
         "planner: {seed: 3}\n";
}

class CmdRoadmap : public ::testing::Test {
 protected:
  // One folder per process: ctest runs these tests in parallel processes.
  fs::path dir =
      fs::temp_directory_path() / ("tensegrone_cmd_roadmap_test-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  int run(const std::string& scenario_text, const fs::path& out) {
    const fs::path in = dir / "s.yaml";
    std::ofstream(in) << scenario_text;
    const std::string cmd = std::string(TENSEGRONE_CLI) + " roadmap " + in.string() + " -o " +
                            out.string() + " > " + (dir / "log").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(CmdRoadmap, WritesTheRoadmapWithAJointGuidePathOverTheWall) {
  const fs::path out = dir / "roadmap.json";
  ASSERT_EQ(run(wallScenario("[roll, fly]"), out), 0);
  std::ifstream f(out);
  const auto j = nlohmann::json::parse(f);
  EXPECT_EQ(j["format"], "tensegrone-roadmap/1");
  EXPECT_EQ(j["scenario"], "wall-cli");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["nodes"][0]["label"], "ground");
  EXPECT_EQ(j["nodes"][0]["kind"], "guard");
  ASSERT_FALSE(j["guide_paths"].empty());
  for (const auto& p : j["guide_paths"]) EXPECT_NE(p["graph"], "ground");  // the wall has no gap
}

TEST_F(CmdRoadmap, NoGuidePathExitsThreeAndBadInputTwo) {
  EXPECT_EQ(run(wallScenario("[roll]"), dir / "none.json"), 3);
  EXPECT_EQ(run("format: tensegrone-scenario/1\nname: x\n", dir / "bad.json"), 2);
  EXPECT_FALSE(fs::exists(dir / "bad.json"));
}

TEST_F(CmdRoadmap, PlateauScenarioTopIsReachedOnlyThroughTheAir) {
  const fs::path out = dir / "plateau.json";
  const std::string cmd = std::string(TENSEGRONE_CLI) + " roadmap " + TENSEGRONE_SOURCE_DIR +
                          "/scenarios/plateau.yaml -o " + out.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream f(out);
  const auto j = nlohmann::json::parse(f);
  ASSERT_FALSE(j["guide_paths"].empty());
  for (const auto& p : j["guide_paths"]) {
    EXPECT_NE(p["graph"], "ground");
    bool flies = false;
    for (const auto& leg : p["legs"]) flies |= leg["mode"] == "fly";
    EXPECT_TRUE(flies);
  }
}

}  // namespace
