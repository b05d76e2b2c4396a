// `tensegrone view` end to end through the CLI binary (built with the whole tree; skipped when only
// test_viz was built).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fixture.hpp"

namespace tensegrone::viz {
namespace {

namespace fs = std::filesystem;
using test::dataPath;

int runCli(const std::string& args, const std::string& err = "/dev/null") {
  const std::string cmd =
      std::string("'") + TENSEGRONE_CLI + "' view " + args + " > /dev/null 2> '" + err + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class ViewCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(TENSEGRONE_CLI))
      GTEST_SKIP() << "the CLI " << TENSEGRONE_CLI << " is not built (build target tensegrone_cli)";
    // One folder per test: ctest runs the tests of this fixture in parallel processes.
    dir_ = fs::path(TENSEGRONE_CLI).parent_path().parent_path() / "viz-artifacts" / "cli" /
           testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string scenario() const { return "'" + dataPath("scenario.yaml") + "'"; }
  fs::path dir_;
};

TEST_F(ViewCommand, WritesThePageAndTheSvg) {
  const fs::path html = dir_ / "view.html", svg = dir_ / "top.svg";
  EXPECT_EQ(runCli(scenario() + " '" + dataPath("plan.json") + "' --roadmap '" +
                   dataPath("roadmap.json") + "' -o '" + html.string() + "' --svg '" +
                   svg.string() + "' --esdf-z 2.5"),
            0);
  ASSERT_TRUE(fs::exists(html));
  ASSERT_TRUE(fs::exists(svg));
  std::ifstream in(html);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"z\":2.5"), std::string::npos);
  EXPECT_NE(text.find("id=\"tg-roadmap\">{"), std::string::npos);
  // Nothing but the two outputs is left behind (the atomic writes' temporary files are gone).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);
}

TEST_F(ViewCommand, RefusesBadInputWithExitCode2) {
  const fs::path bad = dir_ / "bad.json", html = dir_ / "never.html";
  std::ofstream(bad) << "{\"format\": \"tensegrone-plan/1\"";
  EXPECT_EQ(runCli(scenario() + " '" + bad.string() + "' -o '" + html.string() + "'"), 2);
  EXPECT_FALSE(fs::exists(html));
  EXPECT_EQ(runCli(scenario()), 2);  // nothing to write
  EXPECT_EQ(runCli("'" + dataPath("plan.json") + "' -o '" + html.string() + "'"),
            2);  // not a scenario
  EXPECT_FALSE(fs::exists(html));
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_F(ViewCommand, ShowsATraceRunBesideThePlan) {
  const fs::path html = dir_ / "view.html";
  EXPECT_EQ(runCli(scenario() + " '" + dataPath("plan.json") + "' --trace '" +
                   dataPath("trace.json") + "' --run 2 -o '" + html.string() + "'"),
            0);
  const std::string text = slurp(html);
  EXPECT_NE(text.find("id=\"tg-trace\">{"), std::string::npos);
  EXPECT_NE(text.find("\"verdict\":\"wrong_face\""), std::string::npos);
}

TEST_F(ViewCommand, RefusesABadTraceNamingTheFileAndField) {
  const fs::path bad = dir_ / "bad-trace.json", html = dir_ / "never.html", err = dir_ / "err";
  std::string text = slurp(dataPath("trace.json"));
  const std::string from = "\"verdict\": \"reached\"";
  text.replace(text.find(from), from.size(), "\"verdict\": \"fine\"");
  std::ofstream(bad) << text;
  const std::string base =
      scenario() + " '" + dataPath("plan.json") + "' -o '" + html.string() + "'";
  EXPECT_EQ(runCli(base + " --trace '" + bad.string() + "'", err.string()), 2);
  EXPECT_NE(slurp(err).find(bad.string() + ":"), std::string::npos) << slurp(err);
  EXPECT_NE(slurp(err).find("verdict"), std::string::npos) << slurp(err);
  EXPECT_EQ(runCli(base + " --trace '" + dataPath("trace.json") + "' --run 3", err.string()), 2);
  EXPECT_NE(slurp(err).find("runs"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(html));
}

}  // namespace
}  // namespace tensegrone::viz
