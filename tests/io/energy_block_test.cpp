// robot.energy.max_roll_s (docs/scenario.md, docs/energy.md "Endurance"): read strictly, absent
// means no limit, written back only when set, and documented with its default.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"

namespace tensegrone {
namespace {

const std::string kHead =
    "format: tensegrone-scenario/1\nname: e\nworld:\n  bounds: {min: [0, 0, 0], max: [10, 10, "
    "4]}\nrobot:\n";
const std::string kTail = "start: {position: [1, 1]}\ngoal: {position: [8, 8]}\n";

std::string faultOf(const std::string& energy) {
  try {
    (void)io::parseScenario(kHead + "  energy: " + energy + "\n" + kTail, "e.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EnergyBlock, MaxRollIsReadAbsentMeansNoLimitAndRoundTrips) {
  const Scenario set =
      io::parseScenario(kHead + "  energy: {max_roll_s: 1800}\n" + kTail, "e.yaml");
  EXPECT_DOUBLE_EQ(set.robot.energy.max_roll_s, 1800.0);
  EXPECT_DOUBLE_EQ(set.robot.energy.roll_per_m, 1.0);  // the others keep their defaults
  const std::string written = io::writeScenario(set);
  EXPECT_NE(written.find("max_roll_s: 1800"), std::string::npos) << written;
  EXPECT_DOUBLE_EQ(io::parseScenario(written, "w.yaml").robot.energy.max_roll_s, 1800.0);

  const Scenario unset = io::parseScenario(kHead + "  energy: {roll_per_m: 2}\n" + kTail, "e.yaml");
  EXPECT_EQ(unset.robot.energy.max_roll_s, 0.0);
  EXPECT_EQ(io::writeScenario(unset).find("max_roll_s"), std::string::npos);
}

TEST(EnergyBlock, MaxRollMustBePositiveAndANumber) {
  EXPECT_NE(faultOf("{max_roll_s: 0}").find("robot.energy.max_roll_s: must be > 0"),
            std::string::npos);
  EXPECT_NE(faultOf("{max_roll_s: -5}").find("robot.energy.max_roll_s"), std::string::npos);
  EXPECT_NE(faultOf("{max_roll_s: long}").find("robot.energy.max_roll_s"), std::string::npos);
  EXPECT_NE(faultOf("{max_rol_s: 10}").find("max_rol_s"), std::string::npos);  // unknown key
}

TEST(EnergyBlock, ScenarioDocListsMaxRollWithItsDefault) {
  std::ifstream in(std::string(TENSEGRONE_SOURCE_DIR) + "/docs/scenario.md");
  std::stringstream ss;
  ss << in.rdbuf();
  std::istringstream lines(ss.str());
  std::string line, row;
  while (std::getline(lines, line))
    if (line.rfind("| robot.energy.max_roll_s |", 0) == 0) row = line;
  ASSERT_FALSE(row.empty()) << "docs/scenario.md, Fields: no row for robot.energy.max_roll_s";
  EXPECT_NE(row.find("> 0"), std::string::npos) << row;
  EXPECT_NE(row.find("| absent: no limit |"), std::string::npos) << row;
  EXPECT_EQ(Scenario().robot.energy.max_roll_s, 0.0);  // what "absent" reads as
}

}  // namespace
}  // namespace tensegrone
