// robot.physics: every key read with its unit, defaults kept for keys not given, and the scenario
// hash that leaves the block out (docs/scenario.md, docs/plan.md).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/physics_read.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/sha256.hpp"

namespace tensegrone::io {
namespace {

std::string slurp(const std::string& rel) {
  std::ifstream in(std::string(TENSEGRONE_SOURCE_DIR) + "/" + rel, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kHead =
    "format: tensegrone-scenario/1\nname: h\nworld:\n  bounds: {min: [-5, -5, 0], max: [5, 5, "
    "3]}\nrobot:\n  tensegrity: {rod_length: 0.8}\n";
const std::string kTail =
    "  modes: [roll, fly]\nstart: {position: [0, 0]}\ngoal: {position: [3, 3]}\n";

TEST(PhysicsBlock, ReadsEveryKeyIntoItsField) {
  const Scenario s =
      readScenarioFile(std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/good/physics.yaml");
  ASSERT_EQ(s.robot.physics.size(), physicsKeys().size());
  PhysicsSpec base;  // all zero: every field below comes from the file
  const PhysicsSpec p = applyPhysics(base, s.robot.physics);
  EXPECT_EQ(p.rod_mass_kg, 0.12);
  EXPECT_EQ(p.rod_radius_m, 0.01);
  EXPECT_EQ(p.end_mass_kg, 0.015);
  EXPECT_EQ(p.drone_mass_kg, 1.4);
  EXPECT_EQ(p.drone_inertia_kgm2, Vec3(0.02, 0.02, 0.035));
  EXPECT_EQ(p.cable_stiffness_n_per_m, 600.0);
  EXPECT_EQ(p.cable_damping_ns_per_m, 2.5);
  EXPECT_EQ(p.pretension_n, 12.0);
  EXPECT_EQ(p.motor_speed_m_per_s, 0.05);
  EXPECT_EQ(p.friction, 0.9);
  EXPECT_EQ(p.time_step_s, 0.001);
  EXPECT_EQ(p.settle_speed_m_per_s, 0.01);
  EXPECT_EQ(p.settle_time_s, 0.5);
  EXPECT_EQ(p.max_thrust_n, 40.0);
}

TEST(PhysicsBlock, KeysNotGivenKeepTheDefaults) {
  const Scenario s = parseScenario(kHead + "  physics:\n    friction: 0.4\n" + kTail, "f.yaml");
  PhysicsSpec base;
  base.friction = 1.0;
  base.rod_mass_kg = 0.3;
  base.drone_inertia_kgm2 = Vec3(1, 2, 3);
  const PhysicsSpec p = applyPhysics(base, s.robot.physics);
  EXPECT_EQ(p.friction, 0.4);
  EXPECT_EQ(p.rod_mass_kg, 0.3);
  EXPECT_EQ(p.drone_inertia_kgm2, Vec3(1, 2, 3));
  EXPECT_TRUE(parseScenario(kHead + kTail, "g.yaml").robot.physics.empty());
}

TEST(PhysicsBlock, HashLeavesTheBlockOut) {
  const std::string plain = kHead + kTail;
  const std::string block =
      "  physics:\n    rod_mass_kg: 0.2\n\n    # a comment inside\n    drone_inertia_kgm2:\n"
      "      - 0.1\n      - 0.1\n      - 0.2\n";
  const std::string with = kHead + block + kTail;
  const std::string other = kHead + "  physics: \n    rod_mass_kg: 0.25\n" + kTail;
  const std::string expected = sha256Hex(plain);
  EXPECT_EQ(parseScenario(plain, "a.yaml").sha256, expected);
  EXPECT_EQ(parseScenario(with, "b.yaml").sha256, expected);
  EXPECT_EQ(parseScenario(other, "c.yaml").sha256, expected);
  // The block placed first or last in robot: the same rule.
  const std::string first =
      "format: tensegrone-scenario/1\nname: h\nworld:\n  bounds: {min: "
      "[-5, -5, 0], max: [5, 5, 3]}\nrobot:\n" +
      block + "  tensegrity: {rod_length: 0.8}\n" + kTail;
  EXPECT_EQ(parseScenario(first, "d.yaml").sha256, expected);
  EXPECT_EQ(
      parseScenario(plain + "", "e.yaml").sha256,
      parseScenario(kHead + kTail.substr(0, 21) + block + kTail.substr(21), "e2.yaml").sha256);
  // Blank and comment lines after the block stay in the hash: only the block goes.
  const std::string trailing = kHead + block + "\n# after\n" + kTail;
  EXPECT_EQ(parseScenario(trailing, "f.yaml").sha256, sha256Hex(kHead + "\n# after\n" + kTail));
  // Anything else still changes the hash.
  const std::string moved = kHead + block + kTail.substr(0, kTail.size() - 4) + "4]}\n";
  EXPECT_NE(parseScenario(moved, "g.yaml").sha256, expected);
}

TEST(PhysicsBlock, FlowStyleRobotHashesTheWholeFile) {
  const std::string text =
      "format: tensegrone-scenario/1\nname: h\nworld:\n  bounds: {min: [-5, -5, 0], max: [5, 5, "
      "3]}\nrobot: {physics: {friction: 0.5}}\nstart: {position: [0, 0]}\ngoal: {position: [3, "
      "3]}\n";
  const Scenario s = parseScenario(text, "flow.yaml");
  EXPECT_EQ(s.robot.physics.at("friction"), std::vector<double>{0.5});
  EXPECT_EQ(s.sha256, sha256Hex(text));
}

TEST(PhysicsBlock, WriterKeepsTheBlockAndItsHash) {
  const std::string text = slurp("tests/data/good/physics.yaml");
  const Scenario a = parseScenario(text, "physics.yaml");
  const std::string written = writeScenario(a);
  EXPECT_NE(written.find("  physics:\n    rod_mass_kg: 0.12\n"), std::string::npos) << written;
  const Scenario b = parseScenario(written, "written.yaml");
  EXPECT_EQ(b.robot.physics, a.robot.physics);
  // The written file without its block hashes as the written file of the same robot without one.
  Scenario c = a;
  c.robot.physics.clear();
  EXPECT_EQ(b.sha256, sha256Hex(writeScenario(c)));
}

TEST(PhysicsBlock, RefusesBadValuesWithTheirMarks) {
  try {
    parseScenario(kHead + "  physics:\n    friction: -0.1\n    rod_mass_kg: true\n" + kTail,
                  "x.yaml");
    FAIL() << "no fault";
  } catch (const InputError& e) {
    ASSERT_EQ(e.faults().size(), 2u) << e.what();
    EXPECT_EQ(e.faults()[0].str(),
              "x.yaml:8:15: robot.physics.friction: must be in [0, 10], got -0.1");
    EXPECT_EQ(e.faults()[1].str(),
              "x.yaml:9:18: robot.physics.rod_mass_kg: expected a number, got true");
  }
}

}  // namespace
}  // namespace tensegrone::io
