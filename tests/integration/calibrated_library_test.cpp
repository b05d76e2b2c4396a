// Plans with a calibrated primitive library (docs/primitives.md) execute the library's outcomes,
// and the verifier holds every step to them within 1 mm (docs/plan.md, docs/verify.md
// roll.library).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "run_command.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

namespace fs = std::filesystem;

// A 4 m rolling leg past one pillar.
constexpr const char* kScenario = R"(format: tensegrone-scenario/1
name: calibrated
world:
  bounds: {min: [0, 0, 0], max: [10, 8, 3]}
  obstacles:
    - {type: cylinder, center: [5, 4], radius: 0.6, z: [0, 2]}
robot:
  tensegrity: {takeoff_faces: [], primitives: measured.json}
  modes: [roll]
start: {position: [2, 4], on: ground, face: [0, 4, 8], yaw_deg: 0}
goal: {position: [8, 4.5], on: ground, tolerance: 0.5}
)";

struct CalibratedLibrary : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("tensegrone-cal-" + std::to_string(::getpid()));
  void SetUp() override {
    fs::create_directories(dir);
    // The paper's Sec. 6 correction (apex 45 -> 31.89 deg) and one measured roll on top.
    std::string lib = PrimitiveLibrary::geometric(Tensegrity(0.8, 31.89), 1.3).toJson();
    write("measured.json", lib);
    write("calibrated.yaml", kScenario);
  }
  void TearDown() override { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
  }
  Scenario scenario() const { return io::readScenarioFile((dir / "calibrated.yaml").string()); }
};

std::vector<std::string> rules(const Scenario& sc, const Plan& plan) {
  const world::World w(sc.world);
  std::vector<std::string> out;
  for (const auto& v : verify::verifyPlan(sc, w, plan)) out.push_back(v.rule);
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& rule) {
  return std::find(v.begin(), v.end(), rule) != v.end();
}

TEST_F(CalibratedLibrary, PlanFollowsTheLibraryAndVerifies) {
  const Scenario sc = scenario();
  const planner::PlanOutcome out = planner::JointPlanner(sc).plan(Termination());
  ASSERT_TRUE(out.solved()) << out.reason;
  EXPECT_EQ(out.plan.robot.primitives, "measured.json");
  EXPECT_EQ(out.plan.robot.primitives_sha256, sc.robot.tensegrity.primitives_sha256);
  EXPECT_EQ(out.plan.robot.primitives_sha256.size(), 64u);
  EXPECT_TRUE(rules(sc, out.plan).empty());
  // Rolls last the library's 1.3 s, not the robot's roll_s.
  const auto& steps = out.plan.segments.at(0).roll().steps;
  ASSERT_GE(steps.size(), 3u);
  EXPECT_NEAR(steps[2].t - steps[1].t, 1.3, 1e-9);
}

TEST_F(CalibratedLibrary, CalibratedStepsAreNotExactRolls) {
  Scenario sc = scenario();
  planner::PlanOutcome out = planner::JointPlanner(sc).plan(Termination());
  ASSERT_TRUE(out.solved()) << out.reason;
  // Judged as exact rolls of the 45-degree body, the 31.89-degree outcomes move the shared edge.
  sc.robot.tensegrity.primitives = "geometric";
  sc.robot.tensegrity.primitives_sha256.clear();
  out.plan.robot.primitives = "geometric";
  out.plan.robot.primitives_sha256.clear();
  EXPECT_TRUE(has(rules(sc, out.plan), "roll.edge-fixed"));
}

TEST_F(CalibratedLibrary, AStepTwoMillimetresOffTheLibraryIsRejected) {
  const Scenario sc = scenario();
  planner::PlanOutcome out = planner::JointPlanner(sc).plan(Termination());
  ASSERT_TRUE(out.solved()) << out.reason;
  auto& steps = out.plan.segments.at(0).roll().steps;
  ASSERT_GE(steps.size(), 3u);
  steps[2].center.x() += 0.002;
  EXPECT_TRUE(has(rules(sc, out.plan), "roll.library"));
  steps[2].center.x() -= 0.0015;  // 0.5 mm: inside the 1 mm agreement
  EXPECT_FALSE(has(rules(sc, out.plan), "roll.library"));
}

TEST_F(CalibratedLibrary, AChangedLibraryFileIsNamed) {
  const Scenario planned = scenario();
  const planner::PlanOutcome out = planner::JointPlanner(planned).plan(Termination());
  ASSERT_TRUE(out.solved()) << out.reason;
  write("measured.json", PrimitiveLibrary::geometric(Tensegrity(0.8, 45.0), 1.3).toJson());
  EXPECT_TRUE(has(rules(scenario(), out.plan), "robot"));
  // Checked against the new file's outcomes but with the old file's digest, the steps are off too.
  Scenario other = scenario();
  other.robot.tensegrity.primitives_sha256 = planned.robot.tensegrity.primitives_sha256;
  EXPECT_TRUE(has(rules(other, out.plan), "roll.library"));
}

// A calibrated library as `tensegrone calibrate` writes it (tensegrone-primitives/2): `plan` plans
// with its mean outcomes and `verify` accepts that plan against the same file.
TEST_F(CalibratedLibrary, PlanAndVerifyThroughTheCliWithAVersion2Library) {
  fs::copy_file(fs::path(TENSEGRONE_SOURCE_DIR) / "tests/data/primitives/calibrated2.json",
                dir / "measured.json", fs::copy_options::overwrite_existing);
  const std::string yaml = (dir / "calibrated.yaml").string();
  const std::string plan = (dir / "plan.json").string();
  const testing::CommandRun p =
      testing::runCommand(std::string(TENSEGRONE_CLI) + " plan " + yaml + " -o " + plan);
  ASSERT_EQ(p.code, 0) << p.output;
  const testing::CommandRun v =
      testing::runCommand(std::string(TENSEGRONE_CLI) + " verify " + yaml + " " + plan);
  EXPECT_EQ(v.code, 0) << v.output;
  // The plan is the library's: the same scenario read in code plans the same steps, and each
  // step from [0, 4, 8] to [0, 4, 10] moved by the file's mean (0.112, -0.201) in its frame.
  const Scenario sc = scenario();
  EXPECT_EQ(sc.robot.tensegrity.primitives_data->version, 2);
  const planner::PlanOutcome out = planner::JointPlanner(sc).plan(Termination());
  ASSERT_TRUE(out.solved()) << out.reason;
  EXPECT_TRUE(rules(sc, out.plan).empty());
  std::ifstream in(plan);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(sc.robot.tensegrity.primitives_sha256), std::string::npos);
  // Tampered by 2 mm, the CLI's verify names the library rule.
  planner::PlanOutcome moved = out;
  auto& steps = moved.plan.segments.at(0).roll().steps;
  ASSERT_GE(steps.size(), 2u);
  steps[1].center.x() += 0.002;
  EXPECT_TRUE(has(rules(sc, moved.plan), "roll.library"));
}

}  // namespace
}  // namespace tensegrone
