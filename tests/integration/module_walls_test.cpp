// The module walls of docs/architecture.md, checked on the real #include lines by
// scripts/module-graph.sh --check: the sources keep them, a tree that breaks each rule is refused,
// and docs/img/modules.dot is the graph the sources have now.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

using ScriptRun = tensegrone::testing::CommandRun;

ScriptRun script(const std::string& args) {
  return tensegrone::testing::runCommand("bash " + std::string(TENSEGRONE_SOURCE_DIR) +
                                         "/scripts/module-graph.sh " + args);
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(ModuleWalls, TheSourcesKeepTheirWalls) {
  const ScriptRun r = script("--check");
  EXPECT_EQ(r.code, 0) << r.output;
}

struct BadTree : ::testing::Test {
  fs::path root = fs::temp_directory_path() / ("tensegrone-walls-" + std::to_string(::getpid()));
  void SetUp() override {
    fs::remove_all(root);
    write(root / "src/tensegrone/core/math.hpp", "#pragma once\n#include <vector>\n");
    write(root / "src/tensegrone/roadmap/roadmap.hpp",
          "#pragma once\n#include \"tensegrone/core/math.hpp\"\n#include <Eigen/Core>\n");
    write(root / "src/tensegrone/io/ok.cpp", "#include \"tensegrone/core/math.hpp\"\n");
  }
  void TearDown() override { fs::remove_all(root); }
  ScriptRun check() const { return script("--check --root " + root.string()); }
};

TEST_F(BadTree, AGoodTreePasses) {
  const ScriptRun r = check();
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST_F(BadTree, IoIncludingRoadmapIsRefused) {
  write(root / "src/tensegrone/io/bad.cpp",
        "// io may use core only\n#include \"tensegrone/core/math.hpp\"\n"
        "  #  include \"tensegrone/roadmap/roadmap.hpp\"\n");
  const ScriptRun r = check();
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(
      r.output.find("src/tensegrone/io/bad.cpp:3: io includes roadmap, which its wall forbids "
                    "(io may use: core)"),
      std::string::npos)
      << r.output;
}

TEST_F(BadTree, CoreIncludingAnyModuleIsRefused) {
  write(root / "src/tensegrone/core/bad.hpp", "#include \"tensegrone/io/x.hpp\"\n");
  const ScriptRun r = check();
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("core/bad.hpp:1: core includes io, which its wall forbids (core may use: "
                          "nothing)"),
            std::string::npos)
      << r.output;
}

TEST_F(BadTree, ARelativeIncludeIsRefused) {
  write(root / "src/tensegrone/io/rel.cpp", "#include \"../roadmap/roadmap.hpp\"\n");
  const ScriptRun r = check();
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("io/rel.cpp:1:"), std::string::npos) << r.output;
}

TEST_F(BadTree, APublicHeaderWithAThirdPartyIncludeIsRefused) {
  write(root / "src/tensegrone/roadmap/kd.hpp", "#pragma once\n#include <nanoflann.hpp>\n");
  const ScriptRun r = check();
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("roadmap/kd.hpp:2: a public header includes only"), std::string::npos)
      << r.output;
}

TEST_F(BadTree, AModuleWithNoWallAndACMakeDependencyBeyondTheWallAreRefused) {
  write(root / "src/tensegrone/teleport/teleport.cpp", "#include \"tensegrone/core/math.hpp\"\n");
  write(root / "CMakeLists.txt", "tensegrone_module(io DEPS core roadmap PRIVATE_DEPS yaml-cpp)\n");
  const ScriptRun r = check();
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("src/tensegrone/teleport: a module with no wall"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("tensegrone_module(io DEPS ... roadmap)"), std::string::npos) << r.output;
}

TEST(ModuleWalls, ThePictureIsCurrent) {
  const ScriptRun r = script("");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(std::string(TENSEGRONE_SOURCE_DIR) + "/docs/img/modules.dot");
  std::stringstream saved;
  saved << in.rdbuf();
  EXPECT_EQ(r.output, saved.str())
      << "the module graph changed: run scripts/module-graph.sh > docs/img/modules.dot and "
         "scripts/module-graph.sh --svg docs/img/modules.svg";
}

}  // namespace
