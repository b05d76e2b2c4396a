// End to end through the CLI binary: validate prints each bad file's expected lines and exits 2,
// accepts the bundled scenarios; generate writes the same bytes for the same seed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command from the repo root; returns its exit code, stderr into `err`.
int run(const std::string& args, std::string& err) {
  const fs::path tmp = fs::temp_directory_path() / ("tensegrone_cli_" + std::to_string(getpid()));
  const std::string cmd = "cd " TENSEGRONE_SOURCE_DIR " && " TENSEGRONE_CLI " " + args +
                          " >/dev/null 2>" + tmp.string();
  const int status = std::system(cmd.c_str());
  err = slurp(tmp);
  fs::remove(tmp);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool cliBuilt() { return fs::exists(TENSEGRONE_CLI); }

TEST(ValidateGenerateCli, ValidatePrintsEveryBadFilesExpectedLines) {
  if (!cliBuilt()) GTEST_SKIP() << "CLI not built";
  int count = 0;
  for (const auto& e : fs::directory_iterator(fs::path(TENSEGRONE_SOURCE_DIR) / "tests/data/bad")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string name = e.path().stem().string();
    SCOPED_TRACE(name);
    std::string err;
    EXPECT_EQ(run("validate tests/data/bad/" + name + ".yaml", err), 2);
    EXPECT_EQ(err, slurp(e.path().parent_path() / (name + ".expected")));
    ++count;
  }
  EXPECT_GE(count, 30);
}

TEST(ValidateGenerateCli, ValidateAcceptsBundledScenariosAndInfoRuns) {
  if (!cliBuilt()) GTEST_SKIP() << "CLI not built";
  std::string err;
  EXPECT_EQ(run("validate scenarios/*.yaml tests/data/good/*.yaml", err), 0) << err;
  EXPECT_EQ(run("info scenarios/default.yaml", err), 0) << err;
  EXPECT_EQ(run("info tests/data/bad/bad_face.yaml", err), 2);
}

TEST(ValidateGenerateCli, GenerateIsDeterministicAndValid) {
  if (!cliBuilt()) GTEST_SKIP() << "CLI not built";
  const fs::path dir = fs::temp_directory_path() / ("tensegrone_gen_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::string err;
  ASSERT_EQ(run("generate city --seed 5 -o " + (dir / "a.yaml").string(), err), 0) << err;
  ASSERT_EQ(run("generate city --seed 5 -o " + (dir / "b.yaml").string(), err), 0) << err;
  EXPECT_EQ(slurp(dir / "a.yaml"), slurp(dir / "b.yaml"));
  EXPECT_EQ(run("validate " + (dir / "a.yaml").string(), err), 0) << err;
  EXPECT_EQ(run("generate jungle --seed 5 -o " + (dir / "c.yaml").string(), err), 2);
  EXPECT_FALSE(fs::exists(dir / "c.yaml"));
  fs::remove_all(dir);
}

}  // namespace
