// The trace beside its plan: the page embeds the chosen run, its path with rotations that put the
// measured face on the support with the measured yaw (checked on the rigid body's nodes), the roll
// steps' planned and measured centres and the verdicts, all against the trace file read
// independently.
#include "tensegrone/viz/trace_view.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixture.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/trace_json.hpp"
#include "tensegrone/viz/viewer.hpp"

namespace tensegrone::viz {
namespace {

using test::dataPath;
using test::Fixture;
using Json = nlohmann::json;

Json embedded(const std::string& html, const std::string& id) {
  const std::string open = "<script type=\"application/json\" id=\"" + id + "\">";
  const auto a = html.find(open);
  if (a == std::string::npos) return Json();
  const auto b = html.find("</script>", a);
  return Json::parse(html.substr(a + open.size(), b - a - open.size()));
}

struct TraceFixture : Fixture {
  Trace trace = io::readTraceFile(dataPath("trace.json"));
  Json file = Json::parse(io::readFile(dataPath("trace.json")));
  Json page(int run) const {
    ViewOptions o;
    o.trace = &trace;
    o.run = run;
    return embedded(viewerHtml(scenario, world, robot, plan_text, "", o), "tg-trace");
  }
};

TEST(TraceView, EmbedsTheChosenRunWithItsVerdicts) {
  const TraceFixture f;
  for (int run : {1, 2}) {
    const Json t = f.page(run);
    const Json& r = f.file["runs"][run - 1];
    EXPECT_EQ(t["run"], run);
    EXPECT_EQ(t["runs"], 2);
    EXPECT_EQ(t["verdict"], r["verdict"]);
    EXPECT_EQ(t["reason"], r["reason"]);
    ASSERT_EQ(t["legs"].size(), r["legs"].size());
    for (std::size_t i = 0; i < r["legs"].size(); ++i) {
      EXPECT_EQ(t["legs"][i]["verdict"], r["legs"][i]["verdict"]);
      EXPECT_EQ(t["legs"][i]["segment"], r["legs"][i]["segment"]);
    }
    EXPECT_EQ(t["contacts"].size(), r["unexpected_contacts"].size());
  }
  EXPECT_EQ(f.page(2)["verdict"], "wrong_face");
}

TEST(TraceView, RollStepsCarryPlannedAndMeasuredCentres) {
  const TraceFixture f;
  const Json t = f.page(2);
  const Json& rolls = f.file["runs"][1]["rolls"];
  ASSERT_EQ(t["rolls"].size(), rolls.size());
  int other_face = 0;
  for (std::size_t i = 0; i < rolls.size(); ++i) {
    const Json& mine = t["rolls"][i];
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(mine["planned"][k], rolls[i]["planned"]["center"][k].get<double>(), 1e-4);
      EXPECT_NEAR(mine["measured"][k], rolls[i]["measured"]["center"][k].get<double>(), 1e-4);
      const double d = rolls[i]["measured"]["center"][k].get<double>() -
                       rolls[i]["planned"]["center"][k].get<double>();
      d2 += d * d;
    }
    EXPECT_NEAR(mine["error_m"], std::sqrt(d2), 1e-4);
    other_face += mine["same_face"].get<bool>() ? 0 : 1;
  }
  EXPECT_EQ(other_face, 1);  // make_trace.mjs ends run 2's last roll on the face before
}

TEST(TraceView, PathRotationsPutTheMeasuredFaceDownWithTheMeasuredYaw) {
  const TraceFixture f;
  const Json t = f.page(1);
  const Json& path = f.file["runs"][0]["path"];
  ASSERT_EQ(t["path"]["t"].size(), path.size());
  ASSERT_EQ(t["path"]["center"].size(), 3 * path.size());
  ASSERT_EQ(t["path"]["rotation"].size(), 4 * path.size());
  int checked = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Json& c = t["path"]["center"];
    const Vec3 centre(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(centre[k], path[i]["center"][k].get<double>(), 1e-4);
    if (path[i]["face"].is_null()) continue;
    const Json& r = t["path"]["rotation"];
    const Quat q(r[4 * i].get<double>(), r[4 * i + 1].get<double>(), r[4 * i + 2].get<double>(),
                 r[4 * i + 3].get<double>());
    std::vector<std::pair<double, int>> z;
    for (int n = 0; n < 12; ++n) z.push_back({(q * f.robot.nodes_body[n]).z(), n});
    std::sort(z.begin(), z.end());
    std::vector<int> lowest = {z[0].second, z[1].second, z[2].second};
    std::sort(lowest.begin(), lowest.end());
    std::vector<int> face = path[i]["face"].get<std::vector<int>>();
    std::sort(face.begin(), face.end());
    EXPECT_EQ(lowest, face) << "pose " << i;
    EXPECT_NEAR(z[0].first, z[2].first, 1e-4) << "the face is level";
    EXPECT_GT(z[3].first - z[2].first, 1e-3) << "no fourth node on the support";
    // docs/scenario.md: yaw = direction from the centre to the face's lowest-numbered node.
    const Vec3 n = q * f.robot.nodes_body[face[0]];
    const double yaw = rad2deg(std::atan2(n.y(), n.x()));
    EXPECT_NEAR(std::remainder(yaw - path[i]["yaw_deg"].get<double>(), 360.0), 0.0,
                5e-3);  // quaternions kept to 1e-5
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(TraceView, APoseWithNoFaceKeepsTheLastFaceAndTakesItsYaw) {
  const Fixture f;
  MeasuredPose a, b;
  a.face = {0, 4, 8};
  a.face_known = true;
  b.t = 1.0;
  b.yaw_deg = 30.0;  // in the air: no face
  const auto poses = tracePoses({a, b}, f.scenario.robot.tensegrity, {0, 4, 8});
  ASSERT_EQ(poses.size(), 2u);
  const Quat turn(Eigen::AngleAxisd(deg2rad(30.0), Vec3::UnitZ()));
  EXPECT_TRUE(poses[1].rotation.isApprox(turn * poses[0].rotation, 1e-9));
}

TEST(TraceView, RefusesARunTheTraceDoesNotHold) {
  const TraceFixture f;
  try {
    traceViewJson(f.trace, 3, f.scenario, "t.json");
    FAIL() << "run 3 of 2 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("runs"), std::string::npos) << e.what();
  }
  EXPECT_THROW(traceViewJson(f.trace, 0, f.scenario), InputError);
}

TEST(TraceView, WithoutATraceEmbedsNull) {
  const Fixture f;
  const std::string html = viewerHtml(f.scenario, f.world, f.robot, f.plan_text, "");
  EXPECT_NE(html.find("id=\"tg-trace\">null<"), std::string::npos);
}

}  // namespace
}  // namespace tensegrone::viz
