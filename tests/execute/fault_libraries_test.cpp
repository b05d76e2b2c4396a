// The fault-library folder of `simulate --closed-loop --fault-libraries DIR` (docs/execute.md,
// Switching to a damaged body's library): the files it reads and the bad input it refuses.
#include "tensegrone/execute/fault_libraries.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tensegrone/core/error.hpp"

namespace tensegrone::execute {
namespace {

namespace fs = std::filesystem;

std::string library(const std::string& faults) {
  return R"({
 "format": "tensegrone-primitives/2",
 "rolls": [{"from": [0, 4, 10], "to": [0, 4, 8], "dx": 0.1, "dy": 0.2, "dyaw_deg": 10,
            "duration_s": 1.5, "samples": 3, "landed": 3}],
 "provenance": {"samples": 3, "faults": ")" +
         faults + R"("},
 "lost": [{"from": [0, 4, 8], "to": [0, 4, 10]}]
})";
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string failure(const std::string& dir, const Scenario& sc) {
  try {
    readFaultLibraries(dir, sc, physicsDefaults(0.8));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultLibraries, ReadsEachFaultsFileAndRefusesOneThatIsNotWhatItsNameSays) {
  Scenario sc;
  sc.robot.tensegrity.rod_length = 0.8;
  const fs::path dir = fs::path(::testing::TempDir()) / "tensegrone-fault-libraries";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_NE(failure(dir.string(), sc).find("holds no cable_break-C.json"), std::string::npos);
  write(dir / "cable_break-3.json", library("cable_break:3"));
  write(dir / "cable_stuck-0.json", library("cable_stuck:0"));
  write(dir / "other.json", library("cable_break:9"));  // not a fault library's name: not read
  const std::vector<FaultLibrary> libs = readFaultLibraries(dir.string(), sc, physicsDefaults(0.8));
  ASSERT_EQ(libs.size(), 2u);
  EXPECT_EQ(libs[0].fault, "cable_break:3");
  EXPECT_EQ(libs[1].fault, "cable_stuck:0");
  ASSERT_EQ(libs[0].data.lost.size(), 1u);
  EXPECT_EQ(libs[0].data.lost[0].to, (FaceNodes{0, 4, 10}));
  // The file's provenance says another fault: bad input naming the file and the field.
  write(dir / "cable_break-4.json", library("cable_break:5"));
  const std::string e = failure(dir.string(), sc);
  EXPECT_NE(e.find("cable_break-4.json"), std::string::npos) << e;
  EXPECT_NE(e.find("provenance.faults"), std::string::npos) << e;
  fs::remove_all(dir);
  EXPECT_NE(failure(dir.string(), sc).find("is not a folder"), std::string::npos);
}

}  // namespace
}  // namespace tensegrone::execute
