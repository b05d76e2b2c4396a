// The viewer's animation (viewer/src/timeline.js), run in node on the fixture plan: a roll turns
// the body about the edge both faces share (that edge stays fixed, no node dips below the support,
// the body stays rigid, the roll ends on the next step's pose), and a flight passes through its
// samples, which also lie on the B-spline the page draws. Skipped when the build has no viewer
// packages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include "fixture.hpp"

namespace tensegrone::viz {
namespace {

namespace fs = std::filesystem;

std::string run(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int s = pclose(p);
  status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return out;
}

TEST(ViewerTimeline, RollsAboutTheSharedEdgeAndFliesThroughTheSamples) {
  const fs::path build = fs::path(TENSEGRONE_CLI).parent_path().parent_path();
  const fs::path esbuild = build / "viewer" / "node_modules" / "esbuild" / "bin" / "esbuild";
  if (!fs::exists(esbuild))
    GTEST_SKIP() << "no " << esbuild << ": the viewer's npm packages were not installed";
  const fs::path bundle = build / "viz-artifacts" / "timeline_check.bundle.mjs";
  fs::create_directories(bundle.parent_path());
  int status = -1;
  const std::string src = std::string(TENSEGRONE_SOURCE_DIR) + "/tests/viz/timeline_check.mjs";
  run("NODE_PATH='" + (build / "viewer" / "node_modules").string() + "' '" + esbuild.string() +
          "' '" + src + "' --bundle --platform=node --format=esm --log-level=error --outfile='" +
          bundle.string() + "' 2>&1",
      status);
  ASSERT_EQ(status, 0) << "esbuild failed";
  const test::Fixture f;
  const std::string out =
      run("node '" + bundle.string() + "' '" + test::dataPath("plan.json") + "' " +
              std::to_string(f.scenario.robot.tensegrity.roll_s) + " 2>&1",
          status);
  ASSERT_EQ(status, 0) << out;
  const auto r = nlohmann::json::parse(out);
  EXPECT_EQ(r["rolls"], f.rollSteps() - 2);  // every step but each segment's first is a roll
  EXPECT_EQ(r["pieces"], r["rolls"].get<int>() + 1);
  EXPECT_LT(r["edge_moved"].get<double>(), 1e-5);
  EXPECT_LT(r["below_support"].get<double>(), 1e-5);
  EXPECT_LT(r["rigid_error"].get<double>(), 1e-6);
  EXPECT_LT(r["end_error"].get<double>(), 1e-5);
  EXPECT_LT(r["flight_error"].get<double>(), 1e-9);
  EXPECT_LT(r["bspline_error"].get<double>(), 1e-5);
}

}  // namespace
}  // namespace tensegrone::viz
