// The simulator's files: tensegrone-gait/1 and tensegrone-trace/1 round trip byte for byte, and
// the strict readers name FILE:LINE:COL and the field of every fault (docs/sim.md, docs/trace.md).
#include <gtest/gtest.h>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/io/trace_json.hpp"

namespace tensegrone::io {
namespace {

GaitTable sampleGait() {
  GaitTable g;
  g.robot_sha256 = std::string(64, 'a');
  g.seed = 18446744073709551615ULL;
  g.search_settings = "max_candidates_per_roll=64 max_roll_s=6";
  g.rolls.push_back({{0, 4, 8}, {0, 4, 10}, {3, 17}, {-0.125, 0.1}, 0.05, 6.0, true});
  g.rolls.push_back({{0, 4, 10}, {0, 4, 8}, {5}, {-0.2}, 0.04, 5.5, false});
  return g;
}

Trace sampleTrace() {
  Trace t;
  t.scenario = "plateau";
  t.scenario_sha256 = std::string(64, 'b');
  t.plan_sha256 = std::string(64, 'c');
  t.gait_sha256 = std::string(64, 'd');
  t.seed = 7;
  t.perturb = "friction=0.7:1.3";
  RunTrace r;
  r.run = 3;
  r.seed = (1ULL << 53) - 1;
  r.parameters = {{"friction", 0.91}, {"ground_tilt_deg", 1.5}};
  MeasuredPose m{2.5, Vec3(1.0 / 3.0, 2, 0.4), -179.5, {0, 8, 9}, true};
  r.rolls.push_back({0, 1, Vec3(0.3, 2, 0.4), 178.0, {0, 8, 9}, m});
  MeasuredPose unknown{4.0, Vec3(1, 2, 3), 0.0, {0, 0, 0}, false};
  r.flights.push_back({1, 0.25, 0.1, {0, 9, 10}, unknown});
  r.unexpected_contacts.push_back({3.25, 2, "rod 4", Vec3(5, 6, 0.1)});
  r.legs.push_back({0, Verdict::kReached, 0.05, ""});
  r.legs.push_back({1, Verdict::kUnexpectedContact, 0.7, "rod 4 touched obstacle 2"});
  r.path = {m, unknown};
  r.verdict = Verdict::kUnexpectedContact;
  r.reason = "rod 4 touched obstacle 2";
  r.end_error_m = 0.7;
  r.rolled_m = 12.5;
  r.sim_s = 30.0;
  r.steps = 30000;
  t.runs.push_back(r);
  t.summary.runs = 1;
  t.summary.success_rate = 0.0;
  t.summary.end_error_m = {0.7, 0.7};
  t.summary.sim_s = 30.0;
  t.timing = {1.5, 20.0, 20000.0};
  return t;
}

std::string faultsOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no fault)";
}

TEST(GaitFile, RoundTripsByteForByte) {
  const std::string text = writeGaitJson(sampleGait());
  const GaitTable back = parseGaitJson(text, "g.json");
  EXPECT_EQ(back.seed, 18446744073709551615ULL);
  ASSERT_EQ(back.rolls.size(), 2u);
  EXPECT_EQ(back.rolls[0].cables, (std::vector<int>{3, 17}));
  EXPECT_EQ(back.rolls[0].rest_change_m, (std::vector<double>{-0.125, 0.1}));
  EXPECT_TRUE(back.rolls[0].verified);
  EXPECT_FALSE(back.rolls[1].verified);
  EXPECT_EQ(writeGaitJson(back), text);
  EXPECT_EQ(text.substr(0, 33), "{\n \"format\": \"tensegrone-gait/1\",");
}

TEST(GaitFile, StrictFaultsNameLineColumnAndField) {
  const std::string text =
      "{\"format\": \"tensegrone-gait/1\", \"robot_sha256\": \"x\", \"seed\": -1,\n"
      "\"search\": \"s\", \"extra\": 1, \"rolls\": [\n"
      " {\"from\": [0, 4, 8], \"to\": [0, 4, 8], \"cables\": [3, 3, 24],\n"
      "  \"rest_change_m\": [0.1], \"speed_m_per_s\": 0, \"timeout_s\": 5, \"verified\": 1}]}\n";
  const std::string what = faultsOf([&] { parseGaitJson(text, "g.json"); });
  EXPECT_NE(what.find("g.json:1:33: robot_sha256: must be 64 lower-case hex digits"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("g.json:1:54: seed: expected a whole number >= 0, got -1"), std::string::npos)
      << what;
  EXPECT_NE(what.find("g.json:2:16: extra: unknown key \"extra\""), std::string::npos) << what;
  EXPECT_NE(what.find("g.json:3:22: rolls[0].to: must differ from from"), std::string::npos)
      << what;
  EXPECT_NE(what.find("rolls[0].cables[1]: cable 3 is listed twice"), std::string::npos) << what;
  EXPECT_NE(what.find("rolls[0].cables[2]: expected a whole number from 0 to 23, got 24"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("g.json:4:3: rolls[0].rest_change_m: must hold one value per cable (3)"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("rolls[0].speed_m_per_s: must be above 0"), std::string::npos) << what;
  EXPECT_NE(what.find("rolls[0].verified: expected true or false, got 1"), std::string::npos)
      << what;
}

TEST(GaitFile, RefusesARollGivenTwiceAndRepeatedNodes) {
  GaitTable g = sampleGait();
  g.rolls[1] = g.rolls[0];
  g.rolls[1].from = {8, 4, 0};  // the same face, in another order
  EXPECT_NE(faultsOf([&] {
              parseGaitJson(writeGaitJson(g), "g.json");
            }).find("rolls[1]: the roll from this face to that one is given twice"),
            std::string::npos);
  g = sampleGait();
  g.rolls[0].from = {0, 2, 2};
  EXPECT_NE(faultsOf([&] {
              parseGaitJson(writeGaitJson(g), "g.json");
            }).find("rolls[0].from: must name three different nodes"),
            std::string::npos);
}

TEST(TraceFile, RoundTripsByteForByteWithTimingLast) {
  const Trace t = sampleTrace();
  const std::string text = writeTraceJson(t);
  const Trace back = parseTraceJson(text, "t.json");
  EXPECT_EQ(writeTraceJson(back), text);
  ASSERT_EQ(back.runs.size(), 1u);
  const RunTrace& r = back.runs[0];
  EXPECT_EQ(r.seed, (1ULL << 53) - 1);
  EXPECT_EQ(r.parameters.at("friction"), 0.91);
  EXPECT_EQ(r.rolls[0].measured.center.x(), 1.0 / 3.0);
  EXPECT_TRUE(r.rolls[0].measured.face_known);
  EXPECT_FALSE(r.flights[0].landed.face_known);
  EXPECT_EQ(r.legs[1].verdict, Verdict::kUnexpectedContact);
  EXPECT_EQ(r.unexpected_contacts[0].part, "rod 4");
  EXPECT_EQ(back.timing.steps_per_s, 20000.0);
  // Without timing: the same bytes up to it, and nothing after the runs.
  const std::string bare = writeTraceJson(t, false);
  EXPECT_EQ(bare.find("timing"), std::string::npos);
  EXPECT_EQ(text.find("\"timing\""), text.rfind("\"timing\""));
  EXPECT_GT(text.find("\"timing\""), text.rfind("\"runs\""));
  EXPECT_EQ(writeTraceJson(parseTraceJson(bare, "b.json"), false), bare);
}

TEST(TraceFile, StrictFaultsNameLineColumnAndField) {
  std::string text = writeTraceJson(sampleTrace());
  const auto replace = [&text](const std::string& a, const std::string& b) {
    const auto at = text.find(a);
    ASSERT_NE(at, std::string::npos) << a;
    text.replace(at, a.size(), b);
  };
  replace("\"verdict\": \"reached\"", "\"verdict\": \"landed\"");
  replace("\"success_rate\": 0.0", "\"success_rate\": 1.5");
  replace("\"steps\": 30000", "\"steps\": 30000, \"steps\": 1");
  const std::string what = faultsOf([&] { parseTraceJson(text, "t.json"); });
  EXPECT_NE(what.find("t.json:"), std::string::npos);
  EXPECT_NE(what.find("the key \"steps\" is given twice in runs[0]"), std::string::npos) << what;
  replace(", \"steps\": 1", "");
  const std::string what2 = faultsOf([&] { parseTraceJson(text, "t.json"); });
  EXPECT_NE(what2.find("summary.success_rate: must be in [0, 1], got 1.5"), std::string::npos)
      << what2;
  EXPECT_NE(what2.find("runs[0].legs[0].verdict: must be one of reached, off_tolerance"),
            std::string::npos)
      << what2;
  Trace t = sampleTrace();
  t.summary.runs = 2;
  EXPECT_NE(faultsOf([&] {
              parseTraceJson(writeTraceJson(t), "t.json");
            }).find("summary.runs: summary.runs says 2 but runs holds 1"),
            std::string::npos);
  EXPECT_NE(faultsOf([] {
              parseTraceJson("{\"format\": \"tensegrone-plan/1\"}", "p.json");
            }).find("p.json:1:2: format: must be \"tensegrone-trace/1\""),
            std::string::npos);
}

}  // namespace
}  // namespace tensegrone::io

namespace tensegrone::io {
namespace {

// The sample files (the fuzzer's seeds) were written by another JSON writer (Python's json module,
// indent 1): reading and writing them back gives their very bytes.
TEST(SimFiles, SampleFilesReadAndWriteBackIdentically) {
  const std::string dir = std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/sim/";
  const std::string gait = readFile(dir + "gait_small.json");
  EXPECT_EQ(writeGaitJson(parseGaitJson(gait, "gait_small.json")), gait);
  const std::string trace = readFile(dir + "trace_small.json");
  const Trace t = parseTraceJson(trace, "trace_small.json");
  EXPECT_EQ(writeTraceJson(t), trace);
  EXPECT_FALSE(t.runs[0].rolls[1].measured.face_known);
  EXPECT_EQ(t.runs[0].verdict, Verdict::kOffTolerance);
}

}  // namespace
}  // namespace tensegrone::io
