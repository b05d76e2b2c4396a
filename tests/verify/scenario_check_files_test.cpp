// The scenario files against verify::checkScenario: each tests/data/bad/geo_NAME.yaml gives the
// lines of its .expected, and the bundled and good scenarios pass.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify {
namespace {

// Each tests/data/bad/geo_NAME.yaml passes io's checks and gives exactly the lines of its
// .expected from verify::checkScenario (the same lines `tensegrone validate` prints).
TEST(ScenarioCheck, EveryGeometricBadFileGivesItsMessages) {
  ASSERT_EQ(chdir(TENSEGRONE_SOURCE_DIR), 0);
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator("tests/data/bad")) {
    const std::string name = e.path().stem().string();
    if (e.path().extension() != ".yaml" || name.rfind("geo_", 0) != 0) continue;
    ++count;
    const std::string rel = "tests/data/bad/" + name + ".yaml";
    SCOPED_TRACE(rel);
    std::ifstream in("tests/data/bad/" + name + ".expected");
    std::stringstream expected;
    expected << in.rdbuf();
    const Scenario s = io::readScenarioFile(rel);
    const world::World w(s.world);
    std::string got;
    for (const Fault& f : checkScenario(s, w)) got += f.str() + "\n";
    EXPECT_EQ(got, expected.str());
  }
  EXPECT_GE(count, 6);
}

TEST(ScenarioCheck, BundledScenariosAndGoodFilesPass) {
  for (const std::string dir : {"scenarios", "tests/data/good"}) {
    for (const auto& e :
         std::filesystem::directory_iterator(std::string(TENSEGRONE_SOURCE_DIR) + "/" + dir)) {
      if (e.path().extension() != ".yaml") continue;
      SCOPED_TRACE(e.path().string());
      const Scenario s = io::readScenarioFile(e.path().string());
      const world::World w(s.world);
      EXPECT_TRUE(checkScenario(s, w).empty());
    }
  }
}

}  // namespace
}  // namespace tensegrone::verify
