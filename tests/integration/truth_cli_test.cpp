// verify --truth end to end: a small world scanned, planned in its cloud alone, and the plan
// checked against the analytic world it was scanned from (docs/verify.md, "Checking a map's plan
// against the truth"); a post the scan never saw makes the same plan invalid in the truth.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_command.hpp"
#include "tensegrone/io/plan_json.hpp"

namespace {

namespace fs = std::filesystem;

using tensegrone::testing::CommandRun;

CommandRun run(const std::string& args) {
  return tensegrone::testing::runCommand(std::string(TENSEGRONE_CLI) + " " + args);
}

// 10 x 6 m with one trunk between start and goal: the plan must go round it.
const char* const kWorld = R"(format: tensegrone-scenario/1
name: truth-small
world:
  bounds: {min: [0, 0, 0], max: [10, 6, 2]}
)";
const char* const kRest = R"(robot:
  tensegrity: {takeoff_faces: []}
  modes: [roll]
start: {position: [1.5, 3], on: ground, face: [0, 4, 8], yaw_deg: 0}
goal: {position: [8.5, 3], on: ground, tolerance: 0.5}
planner: {seed: 1, time_limit_s: 2.0}
)";
const char* const kTrunk = "    - {type: cylinder, center: [5, 3], radius: 0.6, z: [0, 2]}\n";
const char* const kViews = "[[1.5, 1.5, 1.2], [8.5, 4.5, 1.2], [5, 0.8, 1.2], [5, 5.2, 1.2]]";

struct TruthCli : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("tensegrone-truth-" + std::to_string(::getpid()));
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(TruthCli, APlanMadeInAScanIsCheckedAgainstTheAnalyticWorld) {
  const std::string truth =
      write("truth.yaml", std::string(kWorld) + "  obstacles:\n" + kTrunk + kRest);
  const std::string cloud = (dir / "scan.pcd").string();
  const CommandRun scan = run("scan " + truth +
                              " --view 1.5,1.5,1.2 --view 8.5,4.5,1.2 --view 5,0.8,1.2 "
                              "--view 5,5.2,1.2 --step-deg 1 --seed 3 --cloud " +
                              cloud);
  ASSERT_EQ(scan.code, 0) << scan.output;
  const std::string mapped =
      write("mapped.yaml", std::string(kWorld) +
                               "  map: {file: scan.pcd, resolution_m: 0.1, unknown: free, "
                               "sensor_origins: " +
                               kViews + "}\n" + kRest);
  const std::string plan = (dir / "p.json").string();
  const CommandRun planned = run("plan " + mapped + " -o " + plan);
  ASSERT_EQ(planned.code, 0) << planned.output;
  EXPECT_EQ(run("verify " + mapped + " " + plan).code, 0);

  // Plain verify against the truth: the digests name the map's scenario and file.
  const CommandRun plain = run("verify " + truth + " " + plan);
  EXPECT_EQ(plain.code, 1) << plain.output;
  EXPECT_NE(plain.output.find("scenario: scenario_sha256"), std::string::npos) << plain.output;
  EXPECT_NE(plain.output.find("map: the plan has a map_sha256"), std::string::npos);

  const CommandRun ok = run("verify " + truth + " " + plan + " --truth");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("scenario and map digests not compared"), std::string::npos);
  EXPECT_NE(ok.output.find("support height tolerance 0.055 m"), std::string::npos) << ok.output;
  EXPECT_NE(ok.output.find(": valid"), std::string::npos);

  // The support height tolerance: the plan raised or lowered by 3 cm still rests on the truth's
  // ground (within 5.5 cm), raised by 8 cm it does not.
  const tensegrone::Plan p = tensegrone::io::readPlanFile(plan);
  const auto shifted = [&](double dz) {
    tensegrone::Plan q = p;
    for (auto& s : q.segments) {
      for (auto& st : s.roll().steps) st.center.z() += dz;
    }
    std::ofstream(dir / "shifted.json") << tensegrone::io::writePlanJson(q);
    return run("verify " + truth + " " + (dir / "shifted.json").string() + " --truth");
  };
  EXPECT_EQ(shifted(0.03).code, 0);
  EXPECT_EQ(shifted(-0.03).code, 0);
  const CommandRun high = shifted(0.08);
  EXPECT_EQ(high.code, 1) << high.output;
  EXPECT_NE(high.output.find("roll.contact: the support plane 0.08 m is more than 0.055 m"),
            std::string::npos)
      << high.output;

  // A thin post the scan never saw, where the body rests mid-way: valid in the map, not in the
  // truth.
  ASSERT_FALSE(p.segments.empty());
  const auto& steps = p.segments[0].roll().steps;
  ASSERT_GT(steps.size(), 2u);
  const auto c = steps[steps.size() / 2].center;
  const std::string post =
      write("post.yaml", std::string(kWorld) + "  obstacles:\n" + kTrunk +
                             "    - {type: cylinder, center: [" + std::to_string(c.x()) + ", " +
                             std::to_string(c.y()) + "], radius: 0.05, z: [0, 2]}\n" + kRest);
  const CommandRun bad = run("verify " + post + " " + plan + " --truth");
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("roll.clearance"), std::string::npos) << bad.output;

  EXPECT_EQ(run("verify " + truth + " " + plan + " --truth --map-resolution -1").code, 2);
  const CommandRun alone = run("verify " + truth + " " + plan + " --map-resolution 0.2");
  EXPECT_EQ(alone.code, 2) << alone.output;
  EXPECT_NE(alone.output.find("--map-resolution requires --truth"), std::string::npos);
}

}  // namespace
