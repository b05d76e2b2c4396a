#include "tensegrone/io/plan_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "tensegrone/core/error.hpp"

namespace tensegrone {
namespace {

// A plan whose numbers exercise the writer (irrational coordinates, a turned quaternion); it need
// not be a valid motion: the plan checker's tests (tests/verify) hold plans to the rules.
Plan samplePlan() {
  Plan p;
  p.scenario = "small";
  p.scenario_sha256 = "ab12";
  for (int i = 0; i < 12; ++i) {
    p.robot.nodes_body.push_back(Vec3(std::cos(i * 0.5), std::sin(i * 0.5), 0.1 * i - 0.55) / 3.0);
  }
  p.robot.takeoff_faces = {{0, 9, 10}, {7, 9, 11}};
  p.robot.bounding_radius = 0.4123456789;
  Segment r;
  for (int k = 0; k < 4; ++k) {
    RollStep st;
    st.t = k;
    st.primitive = k == 0 ? "start" : "DL";
    st.face = k % 2 == 0 ? FaceNodes{0, 4, 8} : FaceNodes{0, 4, 10};
    st.center = Vec3(1.0 + k / 3.0, 2.0 + std::sqrt(2.0) * k, 0.2345);
    st.rotation = Quat(Eigen::AngleAxisd(0.3 + k, Vec3(1, 2, 3).normalized()));
    r.roll().steps.push_back(st);
  }
  Segment f;
  f.motion = FlySegment{};
  FlySegment& fs = f.fly();
  fs.t0 = 3.0;
  fs.control_points = {r.roll().steps.back().center, r.roll().steps.back().center, Vec3(5, 3, 1.7),
                       Vec3(8, 3, 0.34), Vec3(8, 3, 0.34)};
  fs.samples = {FlySample{0.0, fs.control_points[0], Vec3::Zero(), Vec3(0.1, 0, 0.2)},
                FlySample{0.5, Vec3(5.5, 3, 1.1), Vec3(1.0 / 3, 0, 0), Vec3::Zero()}};
  p.segments = {r, f};
  p.cost.energy = 12.5;
  p.cost.rolls = 3;
  p.attempts = {"guide path 0: time limit", "guide path 1: energy 12.5, the best so far"};
  p.timing = PlanTiming{1.0 / 3, 2.25, 3.5, 0.125, 7.2};
  p.guide.graph = "joint";
  p.guide.cost = 11.0 / 7;
  GuideLeg roll{Mode::kRoll, kGround, {Vec3(1, 2, 0.3), Vec3(2, 2.5, 0.3)}, 4.5, {}};
  GuideLeg fly{Mode::kFly, kAir, {Vec3(2, 2.5, 0.3), Vec3(5, 3, 1.7), Vec3(8, 3, 0.34)}, 6.0, {}};
  GuideLeg top{Mode::kRoll, 3, {Vec3(8, 3, 0.34)}, 0.0, {}};
  p.guide.legs = {roll, fly, top};
  return p;
}

TEST(PlanJson, RoundTripIsExact) {
  const Plan p = samplePlan();
  const std::string text = io::writePlanJson(p);
  const Plan q = io::parsePlanJson(text, "p.json");
  // Every field the writer writes is read back: the same bytes again, the extra fields included.
  EXPECT_EQ(io::writePlanJson(q), text);
  EXPECT_EQ(q.timing.world, 1.0 / 3);
  EXPECT_EQ(q.timing.total, 7.2);
  EXPECT_EQ(q.attempts, p.attempts);
  EXPECT_EQ(q.guide.graph, "joint");
  EXPECT_EQ(q.guide.cost, 11.0 / 7);
  ASSERT_EQ(q.guide.legs.size(), 3u);
  EXPECT_EQ(q.guide.legs[1].mode, Mode::kFly);
  EXPECT_EQ(q.guide.legs[1].surface, kAir);
  EXPECT_EQ(q.guide.legs[1].polyline, p.guide.legs[1].polyline);
  EXPECT_EQ(q.guide.legs[2].surface, 3);
  EXPECT_EQ(q.guide.legs[0].surface, kGround);
  ASSERT_EQ(q.segments.size(), 2u);
  EXPECT_EQ(q.segments[0].roll().steps[2].center, p.segments[0].roll().steps[2].center);
  EXPECT_EQ(q.segments[0].roll().steps[2].rotation.coeffs(),
            p.segments[0].roll().steps[2].rotation.coeffs());
  EXPECT_EQ(q.segments[1].fly().control_points, p.segments[1].fly().control_points);
  EXPECT_EQ(q.robot.takeoff_faces, p.robot.takeoff_faces);
}

TEST(PlanJson, SpecFieldsArePresent) {
  const std::string text = io::writePlanJson(samplePlan());
  for (const char* key :
       {"\"format\": \"tensegrone-plan/1\"", "\"scenario_sha256\"", "\"stopped_by\"",
        "\"nodes_body\"", "\"bounding_radius\"", "\"knot_interval_s\"", "\"control_points\"",
        "\"timing_ms\"", "\"duration_s\"", "\"rotation\""}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
}

TEST(PlanJson, SyntaxErrorNamesLineAndColumn) {
  try {
    io::parsePlanJson("{\n  \"format\": \"tensegrone-plan/1\",\n  \"seed\": ]\n}", "bad.json");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.faults().size(), 1u);
    EXPECT_EQ(e.faults()[0].file, "bad.json");
    EXPECT_EQ(e.faults()[0].line, 3);
    EXPECT_EQ(e.faults()[0].column, 11);
  }
}

TEST(PlanJson, EveryMissingOrIllTypedFieldIsReported) {
  std::string text = io::writePlanJson(samplePlan());
  text.replace(text.find("\"seed\": 1"), 9, "\"seed\": \"1\"");
  const auto center = text.find("\"center\"");
  text.replace(center, 8, "\"centre\"");
  try {
    io::parsePlanJson(text, "p.json");
    FAIL();
  } catch (const InputError& e) {
    std::string all;
    for (const auto& f : e.faults()) all += f.str() + "\n";
    EXPECT_NE(all.find("p.json: seed: must be a number"), std::string::npos) << all;
    EXPECT_NE(all.find("segments[0].steps[0].center: is missing"), std::string::npos) << all;
  }
}

// A file without the run's extra fields (an older file, a hand-made plan) still reads; a wrong one
// is named.
TEST(PlanJson, ExtraFieldsAreOptionalButChecked) {
  const std::string text = io::writePlanJson(samplePlan());
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  j.erase("timing_ms");
  j.erase("guide");
  j.erase("attempts");
  const Plan q = io::parsePlanJson(j.dump(1), "p.json");
  EXPECT_TRUE(q.attempts.empty());
  EXPECT_TRUE(q.guide.legs.empty());
  EXPECT_EQ(q.timing.total, 0.0);

  j = nlohmann::ordered_json::parse(text);
  j["timing_ms"]["rolling"] = "fast";
  j["guide"]["legs"][1]["mode"] = "hop";
  j["guide"]["legs"][0]["on"] = -4;
  j["guide"]["legs"][2]["polyline"][0] = {1, 2};
  j["attempts"][1] = 3;
  try {
    io::parsePlanJson(j.dump(1), "p.json");
    FAIL();
  } catch (const InputError& e) {
    std::string all;
    for (const auto& f : e.faults()) all += f.str() + "\n";
    EXPECT_EQ(e.faults().size(), 5u) << all;
    for (const char* want :
         {"p.json: timing_ms.rolling: must be a number", "p.json: guide.legs[1].mode: must be",
          "p.json: guide.legs[0].on: must be", "guide.legs[2].polyline[0]: must be an array of 3",
          "p.json: attempts[1]: must be a string"})
      EXPECT_NE(all.find(want), std::string::npos) << want << "\n" << all;
  }
}

}  // namespace
}  // namespace tensegrone
