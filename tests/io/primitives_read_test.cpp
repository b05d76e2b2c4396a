// The primitive library reader (docs/primitives.md): syntax and types, each fault at its line and
// column; the digest is of the bytes parsed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/primitives_json.hpp"
#include "tensegrone/io/sha256.hpp"

namespace tensegrone {
namespace {

namespace fs = std::filesystem;

std::string faultsOf(const std::string& text) {
  try {
    io::parsePrimitives(text, "lib.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expectFault(const std::string& text, const std::string& needle) {
  const std::string what = faultsOf(text);
  EXPECT_NE(what.find(needle), std::string::npos) << "text: " << text << "\nfaults: " << what;
}

TEST(PrimitivesReader, ReadsEveryField) {
  const PrimitiveData d = io::parsePrimitives(R"({
  "format": "tensegrone-primitives/1", "geometric_apex_deg": 31.89, "roll_s": 1.2,
  "primitives": ["DL", "LLD"],
  "rolls": [{"from": [8, 4, 0], "to": [0, 4, 10], "dx": 0.1, "dy": -0.2, "dyaw_deg": 90,
             "duration_s": 2.5, "energy": 0.25},
            {"from": [0, 4, 8], "to": [0, 8, 11], "dx": 0, "dy": 1e-3, "dyaw_deg": -5}]})",
                                              "lib.json");
  EXPECT_EQ(d.file, "lib.json");
  EXPECT_EQ(d.roll_s, 1.2);
  EXPECT_EQ(d.geometric_apex_deg, 31.89);
  ASSERT_TRUE(d.primitives.has_value());
  EXPECT_EQ(*d.primitives, (std::vector<std::string>{"DL", "LLD"}));
  ASSERT_EQ(d.rolls.size(), 2u);
  EXPECT_EQ(d.rolls[0].from, (FaceNodes{8, 4, 0}));
  EXPECT_EQ(d.rolls[0].to, (FaceNodes{0, 4, 10}));
  EXPECT_EQ(d.rolls[0].dy, -0.2);
  EXPECT_EQ(d.rolls[0].dyaw_deg, 90.0);
  EXPECT_EQ(d.rolls[0].duration_s, 2.5);
  EXPECT_EQ(d.rolls[0].energy, 0.25);
  EXPECT_EQ(d.rolls[0].mark, (FileMark{4, 13}));
  EXPECT_EQ(d.rolls[0].from_mark, (FileMark{4, 22}));
  EXPECT_EQ(d.rolls[1].to_mark, (FileMark{6, 39}));
  EXPECT_FALSE(d.rolls[1].duration_s.has_value());
  EXPECT_FALSE(d.rolls[1].energy.has_value());
  const PrimitiveData minimal =
      io::parsePrimitives(R"({"format": "tensegrone-primitives/1"})", "m");
  EXPECT_FALSE(minimal.roll_s || minimal.geometric_apex_deg || minimal.primitives);
  EXPECT_TRUE(minimal.rolls.empty());
}

// tensegrone-primitives/2 (what `tensegrone calibrate` writes): the means as in /1, the spread,
// counts and provenance kept beside them.
TEST(PrimitivesReader, ReadsVersion2WithSpreadAndProvenance) {
  std::ifstream in(std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/primitives/calibrated2.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const PrimitiveData d = io::parsePrimitives(text, "cal.json");
  EXPECT_EQ(d.version, 2);
  ASSERT_EQ(d.rolls.size(), 2u);
  const PrimitiveRollData& r = d.rolls[1];
  EXPECT_EQ(r.from, (FaceNodes{0, 4, 10}));
  EXPECT_EQ(r.to, (FaceNodes{0, 4, 8}));
  EXPECT_DOUBLE_EQ(r.dx, -0.112);
  EXPECT_DOUBLE_EQ(r.dyaw_deg, -12.5);
  EXPECT_DOUBLE_EQ(*r.duration_s, 1.3);
  ASSERT_TRUE(r.spread.has_value());
  EXPECT_DOUBLE_EQ(r.spread->dx, 0.006);
  EXPECT_DOUBLE_EQ(r.spread->dyaw_deg, 1.1);
  EXPECT_DOUBLE_EQ(r.spread->duration_s, 0.04);
  EXPECT_EQ(r.samples, 5);
  EXPECT_EQ(r.landed, 4);
  EXPECT_EQ(r.mark, (FileMark{15, 3}));
  ASSERT_TRUE(d.provenance.has_value());
  EXPECT_EQ(d.provenance->seed, 1u);
  EXPECT_EQ(d.provenance->samples, 5);
  EXPECT_EQ(d.provenance->perturb, "default");
  EXPECT_EQ(d.provenance->gait_sha256.substr(0, 6), "ffeedd");
  EXPECT_EQ(io::parsePrimitives(R"({"format": "tensegrone-primitives/1"})", "a").version, 1);
}

TEST(PrimitivesReader, Version2IsAsStrictAsVersion1) {
  std::ifstream in(std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/primitives/faulty2.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string what = faultsOf(text);
  for (const char* needle : {"lib.json:5:21: rolls[0].spread.dx: must be >= 0",
                             "lib.json:5:93: rolls[0].landed: must be <= samples",
                             "lib.json:7:25: provenance.seed: must be a whole number >= 0",
                             "lib.json:7:55: provenance.perturb: must be a string",
                             "lib.json:7:68: provenance.colour: unknown key"}) {
    EXPECT_NE(what.find(needle), std::string::npos) << needle << "\nfaults: " << what;
  }
  // /1 knows none of the calibration's keys; a duplicate key is refused in /2 too.
  expectFault(R"({"format": "tensegrone-primitives/1", "provenance": {}})",
              "lib.json:1:53: provenance: unknown key");
  expectFault(R"({"format": "tensegrone-primitives/1", "rolls": [{"from": [0, 4, 8], )"
              R"("to": [0, 4, 10], "dx": 0, "dy": 0, "dyaw_deg": 0, "samples": 2}]})",
              "rolls[0].samples: unknown key");
  expectFault(R"({"format": "tensegrone-primitives/2", "provenance": {"seed": 1, "seed": 2}})",
              "the key \"seed\" is given twice in provenance");
}

TEST(PrimitivesReader, TheDigestIsOfTheBytesParsed) {
  const std::string text = "{\"format\": \"tensegrone-primitives/1\"}\n";
  EXPECT_EQ(io::parsePrimitives(text, "a").sha256, io::sha256Hex(text));
  EXPECT_NE(io::parsePrimitives(" " + text, "a").sha256, io::sha256Hex(text));
}

TEST(PrimitivesReader, FaultsNameLineColumnAndField) {
  expectFault(
      R"({"format": "other"})",
      "lib.json:1:12: format: must be \"tensegrone-primitives/1\" or \"tensegrone-primitives/2\"");
  expectFault(R"({"rolls": []})", "lib.json:1:1: missing key \"format\"");
  expectFault(R"({"format": "tensegrone-primitives/1", "extra": 1})",
              "lib.json:1:48: extra: unknown key");
  expectFault(R"({"format": "tensegrone-primitives/1", "format": "x"})",
              "lib.json:1:39: the key \"format\" is given twice in the file");
  expectFault(
      R"({"format": "tensegrone-primitives/1", "rolls": [{"from": [0, 4, 8], "to": [0, 4, 10],
      "dx": 0, "dx": 1, "dy": 0, "dyaw_deg": 0}]})",
      "lib.json:2:16: the key \"dx\" is given twice in rolls[0]");
  expectFault("{\"format\": \"tensegrone-primitives/1\",\n \"primitives\": [\"DD\"]}",
              "lib.json:2:17: primitives[0]: must be a roll sequence");
  expectFault(R"({"format": "tensegrone-primitives/1", "primitives": []})",
              "primitives: must be a non-empty list");
  expectFault(R"({"format": "tensegrone-primitives/1", "rolls": [{"from": [0,4,8], "to": [0,4,10],
      "dx": "1", "dy": 0, "dyaw_deg": 0}]})",
              "lib.json:2:13: rolls[0].dx: must be a number");
  expectFault(R"({"format": "tensegrone-primitives/1", "rolls": [{"from": [0,4,8], "to": [0,4,10],
      "dy": 0, "dyaw_deg": 0}]})",
              "lib.json:1:49: rolls[0]: missing key \"dx\"");
  expectFault(R"({"format": "tensegrone-primitives/1", "rolls": [{"from": [0,4.5,8], "to": [0,4],
      "dx": 0, "dy": 0, "dyaw_deg": 0, "duration_s": 0, "energy": -1}]})",
              "rolls[0].from: node numbers are integers");
  expectFault(R"({"format": "tensegrone-primitives/1", "roll_s": 0, "geometric_apex_deg": 61})",
              "lib.json:1:49: roll_s: must be > 0");
  expectFault(R"({"format": "tensegrone-primitives/1", "roll_s": 0, "geometric_apex_deg": 61})",
              "lib.json:1:74: geometric_apex_deg: must be in (0, 60]");
  expectFault(R"([1, 2])", "lib.json:1:1: must be an object");
}

TEST(PrimitivesReader, EveryFaultOfTheFileIsListedInOrder) {
  const std::string what =
      faultsOf(R"({"format": "tensegrone-primitives/1", "rolls": [{"from": [0,4.5,8], "to": [0,4],
      "dx": 0, "dy": 0, "dyaw_deg": 0, "duration_s": 0, "energy": -1}]})");
  EXPECT_EQ(what,
            "lib.json:1:61: rolls[0].from: node numbers are integers\n"
            "lib.json:1:75: rolls[0].to: must be a node triple\n"
            "lib.json:2:54: rolls[0].duration_s: must be > 0\n"
            "lib.json:2:67: rolls[0].energy: must be >= 0");
}

TEST(PrimitivesReader, SyntaxFaultsComeFromTheJsonParser) {
  expectFault(R"({"format": "tensegrone-primitives/1"} x)", "lib.json:1:39: syntax error");
  expectFault(R"({"format": "tensegrone-primitives/1", "roll_s": 1e999})",
              "lib.json:1:49: number overflow");
  expectFault("{\"format\": \"tensegrone-primitives/1\",\n \"rolls\": [",
              "lib.json:2:12: syntax error");
  expectFault("", "syntax error");
  expectFault(std::string(40, '[') + std::string(40, ']'), "lib.json:1:33: nested deeper than 32");
}

struct PrimitivesFile : testing::Test {
  fs::path dir = fs::temp_directory_path() / ("tensegrone-prim-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string problem(const fs::path& p) {
    try {
      io::readPrimitivesFile(p.string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(PrimitivesFile, AFileThatIsNoLibraryIsBadInput) {
  EXPECT_EQ(problem(dir), dir.string() + ": the file is a directory");
  EXPECT_EQ(problem(dir / "none.json"), (dir / "none.json").string() + ": the file does not exist");
  std::ofstream(dir / "big.json") << std::string(io::kMaxPrimitivesBytes + 1, ' ');
  EXPECT_NE(problem(dir / "big.json").find("is larger than 16 MiB"), std::string::npos);
  std::ofstream(dir / "ok.json") << R"({"format": "tensegrone-primitives/1", "roll_s": 2})";
  EXPECT_EQ(problem(dir / "ok.json"), "");
  EXPECT_EQ(io::readPrimitivesFile((dir / "ok.json").string()).roll_s, 2.0);
}

}  // namespace
}  // namespace tensegrone
