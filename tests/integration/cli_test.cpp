// The CLI's contract for plan and verify: exit codes, messages, files written atomically or not at
// all.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

using CliRun = tensegrone::testing::CommandRun;

CliRun run(const std::string& args) {
  return tensegrone::testing::runCommand(std::string(TENSEGRONE_CLI) + " " + args);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Cli : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("tensegrone-cli-" + std::to_string(::getpid()));
  std::string scenario(const std::string& name) const {
    return std::string(TENSEGRONE_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
  }
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(Cli, PlanWritesAPlanThatVerifies) {
  const auto plan = (dir / "p.json").string();
  const CliRun r =
      run("plan " + scenario("plateau") + " -o " + plan + " --csv " + (dir / "csv").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("fly"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "csv" / "flight.csv"));
  const CliRun v = run("verify " + scenario("plateau") + " " + plan);
  EXPECT_EQ(v.code, 0) << v.output;
  EXPECT_NE(v.output.find("valid"), std::string::npos);
  EXPECT_FALSE(fs::exists(plan + ".tmp~"));
}

// bench: one CSV row per seed (CPU time included) and the Markdown table with every column.
TEST_F(Cli, BenchWritesARowPerSeedAndTheTable) {
  const CliRun r = run("bench plateau --seeds 1-2 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string csv = slurp(dir / "plateau.csv");
  EXPECT_EQ(csv.rfind("seed,solved,valid,", 0), 0u) << csv;
  EXPECT_NE(csv.find(",cpu_ms,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n1,1,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,1,1,"), std::string::npos) << csv;
  const std::string md = slurp(dir / "plateau.md");
  EXPECT_NE(md.find("| plateau | 2 | 100.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("CPU ms median / p95"), std::string::npos) << md;
}

TEST_F(Cli, TamperedPlanIsInvalidWithItsSegmentAndStep) {
  const auto plan = (dir / "p.json").string();
  ASSERT_EQ(run("plan " + scenario("ground_only") + " -o " + plan).code, 0);
  std::string text = slurp(plan);
  // Move the centre of the second step sideways by 5 cm.
  const auto at = text.find("\"center\"", text.find("\"center\"") + 1);
  ASSERT_NE(at, std::string::npos);
  const auto num = text.find_first_of("0123456789", at);
  text.insert(num, "0.05+");  // not JSON any more: unreadable, exit 2
  std::ofstream(dir / "bad.json") << text;
  EXPECT_EQ(run("verify " + scenario("ground_only") + " " + (dir / "bad.json").string()).code, 2);
  // A field changed within JSON: invalid, exit 1, naming segment and step.
  std::string moved = slurp(plan);
  const auto c = moved.find("\"center\"", moved.find("\"center\"") + 1);
  const auto n0 = moved.find_first_of("-0123456789", c);
  const auto n1 = moved.find_first_of(",", n0);
  const double x = std::stod(moved.substr(n0, n1 - n0)) + 0.05;
  moved.replace(n0, n1 - n0, std::to_string(x));
  std::ofstream(dir / "moved.json") << moved;
  const CliRun v = run("verify " + scenario("ground_only") + " " + (dir / "moved.json").string());
  EXPECT_EQ(v.code, 1) << v.output;
  EXPECT_NE(v.output.find("segment 0 step 1"), std::string::npos) << v.output;
}

TEST_F(Cli, NoPlanExitsThreeAndLeavesTheOldFile) {
  // A rolling-only robot whose goal is on another surface (a top) has no plan.
  std::string text = slurp(scenario("plateau"));
  text.replace(text.find("planner:"), 0, "robot: {modes: [roll]}\n");
  std::ofstream(dir / "s.yaml") << text;
  std::ofstream(dir / "old.json") << "old contents";
  const CliRun r = run("plan " + (dir / "s.yaml").string() + " -o " + (dir / "old.json").string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("no plan"), std::string::npos);
  EXPECT_EQ(slurp(dir / "old.json"), "old contents");
}

TEST_F(Cli, BadInputExitsTwoWithFileLineAndField) {
  std::string text = slurp(scenario("default"));
  text.replace(text.find("radius: 1.0"), 11, "radius: -1.0");
  std::ofstream(dir / "s.yaml") << text;
  const CliRun r = run("plan " + (dir / "s.yaml").string() + " -o " + (dir / "p.json").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("radius"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.json"));
  EXPECT_EQ(run("plan").code, 2);
  EXPECT_EQ(run("verify " + scenario("default") + " " + (dir / "missing.json").string()).code, 2);
}

TEST_F(Cli, SameSeedSameBytesTimingsAside) {
  const auto a = (dir / "a.json").string(), b = (dir / "b.json").string();
  // A generous limit: the default one can stop a loaded sanitizer build (a deadline plan is not
  // byte-reproducible, docs/guarantees.md).
  ASSERT_EQ(run("plan " + scenario("paper_fig9") + " -o " + a + " --seed 7 --time-limit 120").code,
            0);
  ASSERT_EQ(run("plan " + scenario("paper_fig9") + " -o " + b + " --seed 7 --time-limit 120").code,
            0);
  auto strip = [](std::string s) {
    const auto t0 = s.find("\"timing_ms\""), t1 = s.find('}', t0);
    return s.erase(t0, t1 - t0);
  };
  EXPECT_EQ(strip(slurp(a)), strip(slurp(b)));
}

TEST_F(Cli, AnInputFileIsNeverWritten) {
  const fs::path sc = dir / "s.yaml";
  fs::copy_file(scenario("plateau"), sc);
  const std::string before = slurp(sc);
  const CliRun r = run("plan " + sc.string() + " -o " + sc.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("refusing to overwrite an input"), std::string::npos) << r.output;
  EXPECT_EQ(run("roadmap " + sc.string() + " -o " + sc.string()).code, 2);
  EXPECT_EQ(run("view " + sc.string() + " -o " + sc.string()).code, 2);
  EXPECT_EQ(slurp(sc), before);
  // A real run leaves its input as it was too.
  EXPECT_EQ(
      run("plan " + sc.string() + " -o " + (dir / "p.json").string() + " --time-limit 120").code,
      0);
  EXPECT_EQ(slurp(sc), before);
}

}  // namespace
