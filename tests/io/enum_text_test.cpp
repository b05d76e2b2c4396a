// The texts of the library's enums in files (io/enum_text.hpp): every enumerator has the text the
// docs give it (docs/plan.md, docs/roadmap.md, docs/scenario.md), and the readers map text to enum.
#include "tensegrone/io/enum_text.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/scenario_yaml.hpp"

namespace tensegrone::io {
namespace {

template <class E>
void expectTexts(const std::vector<std::pair<E, std::string>>& documented) {
  ASSERT_EQ(textsOf<E>().size(), documented.size());
  std::set<std::string> seen;
  for (const auto& [e, text] : documented) {
    EXPECT_EQ(toText(e), text);
    ASSERT_TRUE(fromText<E>(text).has_value()) << text;
    EXPECT_EQ(*fromText<E>(text), e) << text;
    EXPECT_TRUE(seen.insert(text).second) << text << " twice";
  }
  EXPECT_FALSE(fromText<E>("").has_value());
  EXPECT_FALSE(fromText<E>("Budget ").has_value());
}

TEST(EnumText, EveryEnumeratorHasItsDocumentedText) {
  expectTexts<StopReason>({{StopReason::kNone, "none"},
                           {StopReason::kBudget, "budget"},
                           {StopReason::kStall, "stall"},
                           {StopReason::kDeadline, "deadline"},
                           {StopReason::kStopRequested, "stop"}});
  expectTexts<PlannerStatus>({{PlannerStatus::kExactSolution, "solved"},
                              {PlannerStatus::kApproximateSolution, "approximate"},
                              {PlannerStatus::kNoSolution, "no solution"},
                              {PlannerStatus::kTimeout, "timeout"}});
  expectTexts<RollingMethod>(
      {{RollingMethod::kSst, "sst"}, {RollingMethod::kReference, "reference"}});
  expectTexts<CollisionMethod>(
      {{CollisionMethod::kEsdf, "esdf"}, {CollisionMethod::kGuided, "guided"}});
}

const char* kMinimal =
    "format: tensegrone-scenario/1\nname: m\nworld:\n  bounds: {min: [0, 0, 0], max: [10, 10, 4]}\n"
    "start: {position: [1, 1]}\ngoal: {position: [8, 8]}\n";

std::string faultsOf(const std::string& text) {
  try {
    parseScenario(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EnumText, MethodSettingsAreReadAndWrittenAsText) {
  const std::string t = std::string(kMinimal) +
                        "planner:\n  rolling: {planner: reference, geodesic_guide: 0}\n"
                        "  aerial: {collision: guided}\n";
  const Scenario s = parseScenario(t, "t.yaml");
  EXPECT_EQ(s.planner.rolling.planner, RollingMethod::kReference);
  EXPECT_FALSE(s.planner.rolling.geodesic_guide);
  EXPECT_EQ(s.planner.aerial.collision, CollisionMethod::kGuided);
  const std::string written = writeScenario(s);
  EXPECT_NE(written.find("planner: \"reference\""), std::string::npos) << written;
  EXPECT_NE(written.find("geodesic_guide: 0"), std::string::npos) << written;
  EXPECT_NE(written.find("collision: \"guided\""), std::string::npos) << written;
  // The defaults are written as they always were: generated scenarios keep their bytes.
  const std::string defaults = writeScenario(parseScenario(kMinimal, "t.yaml"));
  EXPECT_NE(defaults.find("planner: \"sst\""), std::string::npos);
  EXPECT_NE(defaults.find("geodesic_guide: 1"), std::string::npos);
  EXPECT_NE(defaults.find("collision: \"esdf\""), std::string::npos);
  // A flag also reads as true / false.
  const Scenario b = parseScenario(
      std::string(kMinimal) + "planner:\n  rolling: {geodesic_guide: false}\n", "t.yaml");
  EXPECT_FALSE(b.planner.rolling.geodesic_guide);
}

TEST(EnumText, UnknownMethodOrFlagIsAFaultNamingTheField) {
  const std::string bad_method =
      faultsOf(std::string(kMinimal) + "planner:\n  aerial: {collision: magic}\n");
  EXPECT_NE(bad_method.find("t.yaml:8:"), std::string::npos) << bad_method;
  EXPECT_NE(bad_method.find("collision"), std::string::npos) << bad_method;
  EXPECT_NE(bad_method.find("magic"), std::string::npos) << bad_method;
  const std::string bad_flag =
      faultsOf(std::string(kMinimal) + "planner:\n  rolling: {geodesic_guide: 2}\n");
  EXPECT_NE(bad_flag.find("geodesic_guide"), std::string::npos) << bad_flag;
}

TEST(EnumText, PlanStatusAndStopReasonRoundTripAndUnknownTextsAreRefused) {
  Plan p;
  p.robot.nodes_body.assign(12, Vec3::Zero());  // the reader wants the six-bar's 12 nodes
  p.stopped_by = StopReason::kDeadline;
  const std::string text = writePlanJson(p);
  EXPECT_NE(text.find("\"status\": \"solved\""), std::string::npos);
  EXPECT_NE(text.find("\"stopped_by\": \"deadline\""), std::string::npos);
  const Plan q = parsePlanJson(text, "p.json");
  EXPECT_EQ(q.status, PlannerStatus::kExactSolution);
  EXPECT_EQ(q.stopped_by, StopReason::kDeadline);

  std::string bad = text;
  bad.replace(bad.find("\"solved\""), 8, "\"failed\"");
  try {
    parsePlanJson(bad, "p.json");
    FAIL() << "an unknown status must be refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("p.json"), std::string::npos) << what;
    EXPECT_NE(what.find("status"), std::string::npos) << what;
    EXPECT_NE(what.find("\"solved\""), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace tensegrone::io
