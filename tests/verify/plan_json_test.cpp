#include "tensegrone/io/plan_json.hpp"

#include <gtest/gtest.h>

#include "plan_fixtures.hpp"
#include "tensegrone/core/error.hpp"

namespace tensegrone {
namespace {

Plan samplePlan() {
  const Scenario sc = testing::smallScenario();
  const Tensegrity g(sc.robot.tensegrity);
  Plan p;
  p.scenario = sc.name;
  p.scenario_sha256 = "ab12";
  p.robot = testing::robotOf(sc, g);
  const Pose a = g.restingPose(kGround, 0.0, sc.start.face, sc.start.position, 0.3);
  Segment r;
  r.roll() = testing::rollEast(g, a, 3, 0.0, 1.0);
  Segment f;
  f.motion = FlySegment{};
  f.fly() = testing::hop(r.roll().steps.back().center, Vec3(8, 3, 0.34), 3.0, 1.0);
  f.fly().t0 = 3.0;
  p.segments = {r, f};
  p.cost.energy = 12.5;
  p.cost.rolls = 3;
  p.attempts = {"guide path 0: time limit"};
  return p;
}

TEST(PlanJson, RoundTripIsExact) {
  const Plan p = samplePlan();
  const std::string text = io::writePlanJson(p);
  const Plan q = io::parsePlanJson(text, "p.json");
  EXPECT_EQ(io::writePlanJson(q).substr(0, text.find("\"guide\"")),
            text.substr(0, text.find("\"guide\"")));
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

}  // namespace
}  // namespace tensegrone
